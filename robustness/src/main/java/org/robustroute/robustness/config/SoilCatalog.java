package org.robustroute.robustness.config;

import org.robustroute.graph.config.ConfigFiles;
import org.robustroute.graph.config.ConfigNode;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.robustness.model.ConeIndexCurve;
import org.robustroute.robustness.model.DongBlackSoil;
import org.robustroute.robustness.model.Frost;
import org.robustroute.robustness.model.MixedTrack;
import org.robustroute.robustness.model.Soil;
import org.robustroute.robustness.model.SoilProperties;
import org.robustroute.robustness.model.TableSoil;

/**
 * The soils of {@code config/soils.yaml}, which soil lies under which LAS land class, the top layer depth of the
 * moisture model and the frost settings.
 *
 * @param soils               soils by name, in file order
 * @param classSoil           soil name per LAS class
 * @param defaultSoil         soil of classes not listed and of unpaved roads
 * @param topLayerM           depth of the top layer whose moisture rain raises, metres (eq. 3.18)
 * @param frost               how frost enters the bearing capacity
 * @param properties          capacity spread, saturation and frost coefficient per soil name
 * @param mixedTrack          the reduced moisture effect on tracks of mixed hard and soft material (grade3)
 */
public record SoilCatalog(Map<String, Soil> soils, Map<Integer, String> classSoil, String defaultSoil,
                          double topLayerM, Frost frost, Map<String, SoilProperties> properties,
                          MixedTrack mixedTrack) {
    /** The file name inside the config directory. */
    public static final String FILE = "soils.yaml";
    /** Coefficient of variation of a soil's capacity when neither the soil nor the file gives one (MODELS.md 1). */
    public static final double DEFAULT_CAPACITY_COV = 0.3;

    public SoilCatalog {
        soils = Collections.unmodifiableMap(new LinkedHashMap<>(soils));
        classSoil = Map.copyOf(classSoil);
        properties = Map.copyOf(properties);
    }

    /** @return days below 0 C after which the study's frost form counts the ground as frozen */
    public double frostMinDays() {
        return frost.minDays();
    }

    /** @return the properties of the soil (every soil of the catalog has them) */
    public SoilProperties properties(Soil soil) {
        SoilProperties p = properties.get(soil.name());
        if (p == null) {
            // a soil built outside the catalog (tests): the file's defaults
            return new SoilProperties(DEFAULT_CAPACITY_COV, 2.65, frost.defaultKCm());
        }
        return p;
    }

    /** @return the soil under the LAS class (the default soil when the class is not listed) */
    public Soil soilFor(int landClass) {
        String n = classSoil.getOrDefault(landClass, defaultSoil);
        return soils.get(n);
    }

    /** @return the soil of that name, or null */
    public Soil soil(String name) {
        return soils.get(name);
    }

    /** Reads {@code soils.yaml}. */
    public static SoilCatalog load(ConfigSource source) {
        return read(ConfigFiles.open(source, FILE));
    }

    static SoilCatalog read(ConfigNode n) {
        n.allowOnly("top_layer_m", "capacity_cov", "specific_gravity", "frost", "soils", "land_class_soil",
                "mixed_track");
        double top = n.number("top_layer_m", 0.01, 2, "m");
        double cov = n.number("capacity_cov", 0.01, 2, "(coefficient of variation)", DEFAULT_CAPACITY_COV);
        double gs = n.number("specific_gravity", 1.5, 4, "(G_s of the solids)", 2.65);
        ConfigNode frost = n.child("frost");
        frost.allowOnly("form", "days_below_zero_min", "cohesion_factor", "bearing_depth_m", "frozen_strength_kpa",
                "thaw_capacity_factor", "stefan_k_cm_per_sqrt_c_day");
        Frost.Form form = frost.choiceOr("form", "depth", "depth", "study").equals("study")
                ? Frost.Form.STUDY : Frost.Form.DEPTH;
        Frost f = new Frost(form,
                frost.number("days_below_zero_min", 0, 366, "days"),
                frost.number("cohesion_factor", 1, 1000, "(times the unfrozen cohesion)"),
                frost.number("bearing_depth_m", 0.01, 5, "m"),
                frost.number("frozen_strength_kpa", 10, 100_000, "kPa"),
                frost.number("thaw_capacity_factor", 0.01, 1, "(share of the unfrozen capacity)"),
                frost.number("stefan_k_cm_per_sqrt_c_day", 0.1, 20, "cm per sqrt(C day)"));
        Map<String, Soil> soils = new LinkedHashMap<>();
        Map<String, SoilProperties> props = new LinkedHashMap<>();
        ConfigNode s = n.child("soils");
        for (String name : s.keys()) {
            ConfigNode sn = s.child(name);
            Soil soil = readSoil(sn, name);
            SoilProperties p = new SoilProperties(
                    sn.number("capacity_cov", 0.01, 2, "(coefficient of variation)", cov),
                    sn.number("specific_gravity", 1.5, 4, "(G_s of the solids)", gs),
                    sn.number("stefan_k_cm_per_sqrt_c_day", 0.1, 20, "cm per sqrt(C day)", f.defaultKCm()),
                    sn.has("cone_index") ? readConeIndex(sn.child("cone_index")) : null);
            if (!(p.saturationPct(soil.dryDensityKgM3()) > 0)) {
                throw sn.error("dry_density_kg_m3", "and specific_gravity leave no pore space (saturation moisture "
                        + ConfigNode.fmt(p.saturationPct(soil.dryDensityKgM3())) + " %); the dry density must be"
                        + " below 1000 * G_s kg/m3");
            }
            soils.put(name, soil);
            props.put(name, p);
        }
        if (soils.isEmpty()) {
            throw new DataException(n.file() + ": section 'soils' lists no soil");
        }
        ConfigNode lc = n.child("land_class_soil");
        String dflt = null;
        Map<Integer, String> byClass = new LinkedHashMap<>();
        for (String k : lc.keys()) {
            String soil = lc.text(k, null);
            if (!soils.containsKey(soil)) {
                throw lc.error(k, "names unknown soil '" + soil + "'; known soils: "
                        + String.join(", ", soils.keySet()));
            }
            if (k.equals("default")) {
                dflt = soil;
                continue;
            }
            try {
                byClass.put(Integer.parseInt(k.trim()), soil);
            } catch (NumberFormatException e) {
                throw lc.error(k, "is neither 'default' nor a LAS class number (1 .. 255)");
            }
        }
        if (dflt == null) {
            throw new DataException(n.file() + ": missing field 'land_class_soil.default' (one of "
                    + String.join(", ", soils.keySet()) + ")");
        }
        ConfigNode mixed = n.child("mixed_track");
        mixed.allowOnly("reference_moisture_pct", "moisture_effect_factor");
        MixedTrack mt = new MixedTrack(mixed.number("reference_moisture_pct", 0, 100, "%"),
                mixed.number("moisture_effect_factor", 0, 1, "(share of the moisture effect)"));
        return new SoilCatalog(soils, byClass, dflt, top, f, props, mt);
    }

    private static ConeIndexCurve readConeIndex(ConfigNode n) {
        n.allowOnly("source", "points");
        String source = n.text("source", null);
        if (source == null || source.isBlank()) {
            throw n.error("source", "is missing; name where the cone index points come from");
        }
        List<double[]> rows = n.rows("points", 2);
        double[] w = new double[rows.size()];
        double[] rci = new double[rows.size()];
        for (int i = 0; i < rows.size(); i++) {
            double[] r = rows.get(i);
            String f = "points[" + i + "]";
            checkMoisture(n, f, r[0], i > 0 ? w[i - 1] : Double.NaN);
            if (!(r[1] >= 0 && r[1] <= 100_000)) {
                throw n.error(f, "has cone index " + ConfigNode.fmt(r[1]) + ", outside the allowed range 0 .. 100000"
                        + " kPa");
            }
            w[i] = r[0];
            rci[i] = r[1];
        }
        return new ConeIndexCurve(w, rci, source);
    }

    /** Refuses a point's moisture outside 0 .. 100 % or not above the previous point's (NaN: the first point). */
    private static void checkMoisture(ConfigNode n, String field, double w, double previous) {
        if (!(w >= 0 && w <= 100)) {
            throw n.error(field, "has moisture " + ConfigNode.fmt(w) + ", outside the allowed range 0 .. 100 %");
        }
        if (!Double.isNaN(previous) && !(w > previous)) {
            throw n.error(field, "has moisture " + ConfigNode.fmt(w) + " %, not above the previous point's "
                    + ConfigNode.fmt(previous) + " %; list points by increasing moisture");
        }
    }

    private static Soil readSoil(ConfigNode n, String name) {
        String model = n.choice("model", "dong-black-soil", "table");
        double gamma = n.number("unit_weight_kn_m3", 5, 30, "kN/m3");
        double rho = n.number("dry_density_kg_m3", 500, 3000, "kg/m3");
        if (model.equals("dong-black-soil")) {
            n.allowOnly("model", "unit_weight_kn_m3", "dry_density_kg_m3", "capacity_cov", "specific_gravity",
                    "stefan_k_cm_per_sqrt_c_day", "cone_index");
            return new DongBlackSoil(name, gamma, rho);
        }
        n.allowOnly("model", "unit_weight_kn_m3", "dry_density_kg_m3", "points", "capacity_cov", "specific_gravity",
                "stefan_k_cm_per_sqrt_c_day", "cone_index");
        List<double[]> rows = n.rows("points", 3);
        double[] w = new double[rows.size()];
        double[] c = new double[rows.size()];
        double[] phi = new double[rows.size()];
        for (int i = 0; i < rows.size(); i++) {
            double[] r = rows.get(i);
            String f = "points[" + i + "]";
            checkMoisture(n, f, r[0], i > 0 ? w[i - 1] : Double.NaN);
            if (!(r[1] >= 0 && r[1] <= 5000)) {
                throw n.error(f, "has cohesion " + ConfigNode.fmt(r[1]) + ", outside the allowed range 0 .. 5000 kPa");
            }
            if (!(r[2] >= 0 && r[2] <= 60)) {
                throw n.error(f, "has friction angle " + ConfigNode.fmt(r[2])
                        + ", outside the allowed range 0 .. 60 degrees");
            }
            w[i] = r[0];
            c[i] = r[1];
            phi[i] = r[2];
        }
        return new TableSoil(name, w, c, phi, gamma, rho);
    }
}
