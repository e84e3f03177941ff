package org.robustroute.app.cli;

import java.util.Locale;
import java.util.concurrent.Callable;
import org.robustroute.graph.ConfigSource;
import org.robustroute.robustness.BearingAssessment;
import org.robustroute.robustness.BearingModel;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.GroundFriction;
import org.robustroute.robustness.Vehicle;
import org.robustroute.robustness.Weather;
import java.util.ArrayList;
import java.util.List;
import org.robustroute.robustness.model.BearingCapacity;
import org.robustroute.robustness.model.BearingCriterion;
import org.robustroute.robustness.model.ContactPressure;
import org.robustroute.robustness.model.FrictionSurface;
import org.robustroute.robustness.model.GoldIce;
import org.robustroute.robustness.model.SlopeLimits;
import org.robustroute.robustness.model.Soil;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code robustroute trafficability}: why ground is open or closed for a vehicle and weather: the maximum slope
 * per surface dry and wet, and each soil's bearing capacity and success probability against moisture.
 */
@Command(name = "trafficability", mixinStandardHelpOptions = true,
        description = "Print a vehicle's slope limits per surface and each soil's bearing capacity against moisture.")
public final class TrafficabilityCommand implements Callable<Integer> {
    @Mixin
    VehicleWeatherOptions vehicleWeather;

    @Mixin
    ConfigOption config;

    @Range(min = 0.1, max = 50, unit = "%")
    @Option(names = "--moisture-step", defaultValue = "2", description = "moisture step of the soil tables, %% "
            + "(0.1 .. 50 %%; default ${DEFAULT-VALUE})")
    double step;

    @Range(min = 0, max = 100, unit = "%")
    @Option(names = "--moisture-max", defaultValue = "50", description = "largest moisture of the soil tables, %% "
            + "(0 .. 100 %%; default ${DEFAULT-VALUE})")
    double maxMoisture;

    @Override
    public Integer call() {
        if (!(step > 0) || !(maxMoisture > 0 && maxMoisture <= 100)) {
            throw new IllegalArgumentException("--moisture-step must be positive and --moisture-max in 0 .. 100 %");
        }
        ConfigSource cs = config.source();
        Conditions c = Conditions.load(cs, vehicleWeather.vehicle(), vehicleWeather.weather(), null);
        Vehicle v = c.vehicle();
        Weather w = c.weather();
        ContactPressure cp = v.contactPressure(c.settings().mmp());
        System.out.printf(Locale.ROOT, "vehicle %s: %s, %.0f kg, ground pressure %.1f kPa over a %.3f m contact (%s),"
                        + " tipping angle %.1f deg, ice needed %.1f cm (Gold, A = %.1f kg/cm2)%n", v.name(),
                v.kind().name().toLowerCase(Locale.ROOT), v.massKg(), cp.pressureKpa(), cp.widthM(),
                (v.kind() == Vehicle.Kind.TRACKED ? "tracks, " : "") + v.pressureModel().configName(),
                Math.toDegrees(v.tippingAngleRad()), GoldIce.requiredThicknessCm(v.massKg(),
                        c.settings().goldAKgPerCm2()), c.settings().goldAKgPerCm2());
        GroundFriction f = new GroundFriction(c.settings(), w);
        boolean frozen = GroundFriction.isFrozenGround(w, c.settings().soils().frostMinDays());
        double minP = c.settings().minEdgeProbability();
        System.out.printf(Locale.ROOT, "weather %s: season moisture %.1f %%, rain %.1f mm in 24 h, %.1f C, %.0f days"
                        + " below 0, ice %.1f cm; surfaces %s, ground %s%n%n", w.name(), w.seasonMoisturePct(),
                w.rain24hMm(), w.temperatureC(), w.daysBelowZero(), w.iceThicknessCm(),
                f.wetShare() >= 1 ? "wet" : f.wetShare() > 0 ? String.format(Locale.ROOT, "%.0f %% wet",
                        100 * f.wetShare()) : "dry", frozen ? "frozen" : "not frozen");

        System.out.println("maximum climbing slope atan(mu) per surface, degrees");
        System.out.printf(Locale.ROOT, "%-9s %7s %8s %7s %8s   %s%n", "surface", "mu dry", "max dry", "mu wet",
                "max wet", "now (" + w.name() + ")");
        for (FrictionSurface s : FrictionSurface.values()) {
            String now = "";
            if (s.ordinal() <= FrictionSurface.OFFROAD.ordinal()) {
                now = String.format(Locale.ROOT, "%.1f deg as %s", Math.toDegrees(SlopeLimits.climbAngle(f.mu(s))),
                        f.effective(s).configName());
            }
            System.out.printf(Locale.ROOT, "%-9s %7.2f %8.1f %7.2f %8.1f   %s%n", s.configName(), f.muDry(s),
                    Math.toDegrees(SlopeLimits.climbAngle(f.muDry(s))), f.muWet(s),
                    Math.toDegrees(SlopeLimits.climbAngle(f.muWet(s))), now);
        }

        BearingModel bm = new BearingModel(c.settings(), v);
        boolean study = c.settings().probabilityForm() == org.robustroute.robustness.model.ProbabilityForm.STUDY;
        System.out.printf(Locale.ROOT, "%nbearing: %s criterion, %s form, an edge closes below P %.2f%n",
                bm.criterion().configName(), c.settings().probabilityForm().configName(), minP);
        boolean rci = bm.criterion() == BearingCriterion.CONE_INDEX;
        // the other criterion too, where the vehicle and every soil give its data
        List<BearingModel> criteria = new ArrayList<>();
        criteria.add(new BearingModel(c.settings(), v, BearingCriterion.TERZAGHI));
        if (v.vehicleConeIndexKpa() > 0 && c.settings().soils().properties().values().stream()
                .allMatch(p -> p.coneIndex() != null)) {
            criteria.add(new BearingModel(c.settings(), v, BearingCriterion.CONE_INDEX));
        }
        for (Soil soil : c.settings().soils().soils().values()) {
            BearingAssessment now = bm.assess(soil, w);
            System.out.printf(Locale.ROOT, "%nsoil %s: now %.1f %% moisture (saturation %.1f %%)%s, frost depth %.0f cm,"
                            + " %s %.0f kPa, P %.3f -> %s%n", soil.name(), now.moisturePct(), bm.saturationPct(soil),
                    now.frozen() ? " (frozen)" : now.thawing() ? " (thawing)" : "", 100 * now.frostDepthM(),
                    rci ? "RCI" : "q_f", now.qfKpa(), now.probability(), now.probability() >= minP ? "open" : "closed");
            System.out.printf(Locale.ROOT, "%8s %8s %7s %10s %10s %7s %9s%n", "w %", "c kPa", "phi",
                    rci ? "RCI kPa" : "q_f kPa",
                    study ? "sigma kPa" : "design kPa", "P", "sink m");
            for (double m = 0; m <= maxMoisture + 1e-9; m += step) {
                BearingAssessment a = bm.assessAt(soil, m, w);
                // sinkage of eq. 3.10, a diagnostic only
                double sink = BearingCapacity.sinkageM(cp.pressureKpa(), a.cohesionKpa(), a.phiDeg(), cp.widthM(),
                        soil.unitWeightKnM3());
                System.out.printf(Locale.ROOT, "%8.1f %8.1f %7.2f %10.0f %10.0f %7.3f %9.3f%n", m, a.cohesionKpa(),
                        a.phiDeg(), a.qfKpa(), study ? a.sigmaKpa() : a.designQfKpa(), a.probability(), sink);
            }
            for (BearingModel m : criteria) {
                double cut = cutOff(m, soil, w, minP);
                String what = m.criterion() == BearingCriterion.CONE_INDEX
                        ? String.format(Locale.ROOT, "cone index, RCI vs VCI %.0f kPa", m.demandKpa())
                        : "Terzaghi";
                if (!Double.isNaN(cut)) {
                    System.out.printf(Locale.ROOT, "  stops carrying %s at %.2f %% moisture (%s, P below %.2f)%n",
                            v.name(), cut, what, minP);
                }
            }
        }
        return 0;
    }

    /** @return the first moisture where open ground closes, wetter than where it is open; NaN when none */
    private double cutOff(BearingModel bm, Soil soil, Weather w, double minP) {
        double lastOpen = Double.NaN;
        for (double m = 0; m <= maxMoisture + 1e-9; m += 0.25) {
            if (open(bm.assessAt(soil, m, w).probability(), minP)) {
                lastOpen = m;
            } else if (!Double.isNaN(lastOpen)) {
                return cutOff(bm, soil, w, lastOpen, m, minP);
            }
        }
        return Double.NaN;
    }

    /** @return true when the weighting leaves ground of that bearing probability open */
    private static boolean open(double p, double minP) {
        return p > 0 && p >= minP;
    }

    /** @return the moisture where the edge closes between an open and a closed moisture, by bisection */
    private static double cutOff(BearingModel bm, Soil soil, Weather w, double open, double closed, double minP) {
        double lo = open;
        double hi = closed;
        for (int i = 0; i < 60; i++) {
            double mid = (lo + hi) / 2;
            if (open(bm.assessAt(soil, mid, w).probability(), minP)) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return hi;
    }
}
