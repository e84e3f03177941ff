package org.robustroute.robustness.config;

import org.robustroute.graph.config.ConfigFiles;
import org.robustroute.graph.config.ConfigNode;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.Map;
import org.robustroute.graph.ConfigSource;
import org.robustroute.robustness.index.CombinationMethod;
import org.robustroute.robustness.index.CombinationRule;
import org.robustroute.robustness.model.FrictionSurface;
import org.robustroute.robustness.model.BearingCriterion;
import org.robustroute.robustness.model.FrictionTable;
import org.robustroute.robustness.model.MmpConstants;
import org.robustroute.robustness.model.ProbabilityForm;
import org.robustroute.robustness.model.Wetness;

/**
 * Every parameter of the physical and robustness models, from {@code config/surfaces.yaml},
 * {@code config/soils.yaml}, {@code config/ice.yaml} and {@code config/robustness.yaml}.
 *
 * @param friction                 mu dry and wet per surface
 * @param wetness                  the default wetness model and its thresholds
 * @param soils                    soils, soil per land class, frost
 * @param goldAKgPerCm2            Gold's safety constant A, kg/cm2
 * @param iceSigmaCm               standard deviation of the ice thickness, cm
 * @param slopeSigmaDeg            standard deviation of measured slopes on a DEM of the reference pixel, degrees
 * @param slopeReferencePixelM     DEM pixel side at which slopes have {@code slopeSigmaDeg}, metres
 * @param bearingMoistureDeltaPct  moisture error for the bearing sigma, percentage points
 * @param bearingTemperatureDeltaC temperature error for the bearing sigma, degrees C
 * @param bearingMinRelativeSigma  lower bound of the bearing sigma as a share of q_f
 * @param combination              how factors combine into the index
 * @param minEdgeProbability       edges less likely than this to succeed are closed
 * @param bearingOnUnpavedRoads    whether road edges with an off-road surface are checked for bearing capacity
 * @param threatHeightM            height of an observer or radar above the ground, metres
 * @param targetHeightM            height of the vehicle for line of sight, metres
 * @param lineOfSightStepM         step of the terrain check between threat and vehicle, metres
 * @param edgeSampleStepM          largest distance between exposure samples along an edge, metres
 * @param probabilityForm          reliability index (default) or the study's erf form
 * @param slopeCorrelationM        correlation length L_c of the slope factor along a route, metres
 * @param bearingCorrelationM      correlation length L_c of the bearing factor along a route, metres
 * @param mmp                      constants of the mean maximum pressure formulas
 * @param defaultRouteMinSuccess   success probability the default route under conditions must reach
 * @param defaultRouteCandidates   routes of the time vs robustness front scored for the default route, at most
 * @param bearingCriterion         Terzaghi's q_f against the ground pressure, or the cone index (NRMM)
 */
public record ModelSettings(FrictionTable friction, Wetness wetness, SoilCatalog soils, double goldAKgPerCm2,
                            double iceSigmaCm, double slopeSigmaDeg, double slopeReferencePixelM,
                            double bearingMoistureDeltaPct,
                            double bearingTemperatureDeltaC, double bearingMinRelativeSigma,
                            CombinationRule combination, double minEdgeProbability, boolean bearingOnUnpavedRoads,
                            double threatHeightM, double targetHeightM, double lineOfSightStepM,
                            double edgeSampleStepM, ProbabilityForm probabilityForm, double slopeCorrelationM,
                            double bearingCorrelationM, MmpConstants mmp, double defaultRouteMinSuccess,
                            int defaultRouteCandidates, BearingCriterion bearingCriterion) {

    /** @return the same settings with another probability form (for the study's reference figures) */
    public ModelSettings withProbabilityForm(ProbabilityForm form) {
        return new ModelSettings(friction, wetness, soils, goldAKgPerCm2, iceSigmaCm, slopeSigmaDeg,
                slopeReferencePixelM, bearingMoistureDeltaPct, bearingTemperatureDeltaC, bearingMinRelativeSigma, combination,
                minEdgeProbability, bearingOnUnpavedRoads, threatHeightM, targetHeightM, lineOfSightStepM,
                edgeSampleStepM, form, slopeCorrelationM, bearingCorrelationM, mmp, defaultRouteMinSuccess,
                defaultRouteCandidates, bearingCriterion);
    }

    /** @return the same settings with another bearing criterion */
    public ModelSettings withBearingCriterion(BearingCriterion c) {
        return new ModelSettings(friction, wetness, soils, goldAKgPerCm2, iceSigmaCm, slopeSigmaDeg,
                slopeReferencePixelM, bearingMoistureDeltaPct, bearingTemperatureDeltaC, bearingMinRelativeSigma, combination,
                minEdgeProbability, bearingOnUnpavedRoads, threatHeightM, targetHeightM, lineOfSightStepM,
                edgeSampleStepM, probabilityForm, slopeCorrelationM, bearingCorrelationM, mmp, defaultRouteMinSuccess,
                defaultRouteCandidates, c);
    }

    /**
     * MODELS.md section 1: sigma_theta grows with the DEM's pixel, since a coarser DEM smooths away more of the
     * slopes a vehicle meets. Decision: in proportion to the pixel side above the reference (config:
     * {@code sigma.slope_deg} at {@code sigma.slope_reference_dem_pixel_m}), never below {@code slope_deg}.
     *
     * @param demPixelM the largest pixel side of the DEM the grades come from, metres; NaN when unknown
     * @return the standard deviation of a slope read from that DEM, degrees
     */
    public double slopeSigmaDeg(double demPixelM) {
        return Double.isFinite(demPixelM) ? slopeSigmaDeg * Math.max(1, demPixelM / slopeReferencePixelM)
                : slopeSigmaDeg;
    }

    /** @return the settings of the config source, every file validated */
    public static ModelSettings load(ConfigSource source) {
        ConfigNode surfaces = ConfigFiles.open(source, "surfaces.yaml");
        surfaces.allowOnly("friction", "wetness");
        ConfigNode f = surfaces.child("friction");
        String[] names = new String[FrictionSurface.values().length];
        for (int i = 0; i < names.length; i++) {
            names[i] = FrictionSurface.values()[i].configName();
        }
        f.allowOnly(names);
        Map<FrictionSurface, double[]> mu = new EnumMap<>(FrictionSurface.class);
        for (FrictionSurface s : FrictionSurface.values()) {
            ConfigNode sn = f.child(s.configName());
            sn.allowOnly("mu_dry", "mu_wet");
            double dry = sn.number("mu_dry", 0.01, 2, "");
            double wet = sn.number("mu_wet", 0.01, dry, "(at most mu_dry)");
            mu.put(s, new double[]{dry, wet});
        }
        ConfigNode w = surfaces.child("wetness");
        w.allowOnly("model", "threshold_rain_24h_mm", "continuous_full_wet_rain_24h_mm");
        Wetness wetness = new Wetness(Wetness.Model.parse(w.choice("model", "threshold", "continuous")),
                w.number("threshold_rain_24h_mm", 0, 500, "mm"),
                w.number("continuous_full_wet_rain_24h_mm", 0.1, 500, "mm"));

        SoilCatalog soils = SoilCatalog.load(source);

        ConfigNode ice = ConfigFiles.open(source, "ice.yaml");
        ice.allowOnly("gold_a_kg_per_cm2", "thickness_sigma_cm");
        double goldA = ice.number("gold_a_kg_per_cm2", 1, 20, "kg/cm2");
        double iceSigma = ice.number("thickness_sigma_cm", 0.1, 100, "cm");

        ConfigNode r = ConfigFiles.open(source, "robustness.yaml");
        r.allowOnly("probability_form", "bearing_criterion", "sigma", "correlation_length_m", "ground_pressure",
                "default_route",
                "combination", "edges", "exposure");
        ProbabilityForm form = ProbabilityForm.parse(r.choiceOr("probability_form", "reliability", "reliability",
                "study"));
        ConfigNode cl = r.child("correlation_length_m");
        cl.allowOnly("slope", "bearing");
        ConfigNode gp = r.child("ground_pressure");
        gp.allowOnly("mmp_wheeled_k_by_axles", "mmp_tracked_k");
        ConfigNode kn = gp.child("mmp_wheeled_k_by_axles");
        Map<Integer, Double> ks = new LinkedHashMap<>();
        for (String k : kn.keys()) {
            int axles;
            try {
                axles = Integer.parseInt(k.trim());
            } catch (NumberFormatException ex) {
                throw kn.error(k, "is not an axle count (1 .. 12)");
            }
            if (axles < 1 || axles > 12) {
                throw kn.error(k, "is not an axle count (1 .. 12)");
            }
            ks.put(axles, kn.number(k, 0.1, 20, ""));
        }
        if (ks.isEmpty()) {
            throw gp.error("mmp_wheeled_k_by_axles", "lists no axle count; give K for at least one (Larminie 1992)");
        }
        MmpConstants mmp = new MmpConstants(ks, gp.number("mmp_tracked_k", 0.1, 20, ""));
        BearingCriterion criterion = BearingCriterion.parse(r.choiceOr("bearing_criterion", "terzaghi", "terzaghi",
                "cone_index"));
        if (criterion == BearingCriterion.CONE_INDEX) {
            for (var e : soils.soils().keySet()) {
                if (soils.properties().get(e).coneIndex() == null) {
                    throw new org.robustroute.graph.DataException(source.describe("soils.yaml")
                            + ": soil '" + e + "' has no cone_index, which bearing_criterion: cone_index of"
                            + " robustness.yaml needs; give its points or choose terzaghi");
                }
            }
        }
        ConfigNode dr = r.child("default_route");
        dr.allowOnly("min_success_probability", "candidates");
        ConfigNode sg = r.child("sigma");
        sg.allowOnly("slope_deg", "slope_reference_dem_pixel_m", "bearing_moisture_delta_pct",
                "bearing_temperature_delta_c",
                "bearing_min_relative");
        ConfigNode c = r.child("combination");
        c.allowOnly("method", "weights", "default_weight");
        CombinationMethod method = CombinationMethod.parse(c.choice("method", "product", "geometric_mean",
                "minimum"));
        Map<String, Double> weights = new LinkedHashMap<>();
        ConfigNode wn = c.optionalChild("weights");
        if (wn != null) {
            for (String k : wn.keys()) {
                weights.put(k, wn.number(k, 0, 1000, ""));
            }
        }
        CombinationRule rule = new CombinationRule(method, weights, c.number("default_weight", 0, 1000, "", 1));
        ConfigNode e = r.child("edges");
        e.allowOnly("min_success_probability", "bearing_on_unpaved_roads");
        ConfigNode x = r.child("exposure");
        x.allowOnly("threat_height_m", "target_height_m", "line_of_sight_step_m", "edge_sample_step_m");
        return new ModelSettings(new FrictionTable(mu), wetness, soils, goldA, iceSigma,
                sg.number("slope_deg", 0.01, 20, "degrees"),
                sg.number("slope_reference_dem_pixel_m", 0.1, 10_000, "m"),
                sg.number("bearing_moisture_delta_pct", 0, 50, "%"),
                sg.number("bearing_temperature_delta_c", 0, 30, "C"),
                sg.number("bearing_min_relative", 0.001, 1, "(share of q_f)"),
                rule,
                e.number("min_success_probability", 0, 1, ""),
                e.choice("bearing_on_unpaved_roads", "true", "false").equals("true"),
                x.number("threat_height_m", 0, 1000, "m"),
                x.number("target_height_m", 0, 100, "m"),
                x.number("line_of_sight_step_m", 1, 1000, "m"),
                x.number("edge_sample_step_m", 1, 1000, "m"),
                form, cl.number("slope", 1, 100_000, "m"), cl.number("bearing", 1, 100_000, "m"), mmp,
                dr.number("min_success_probability", 0, 1, ""), dr.integer("candidates", 2, 64, "routes"), criterion);
    }
}
