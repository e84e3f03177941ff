package org.robustroute.robustness.config;

import org.robustroute.graph.config.ConfigFiles;
import org.robustroute.graph.config.ConfigNode;
import java.util.EnumSet;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.rules.AccessConfig;
import org.robustroute.graph.rules.AccessValue;
import org.robustroute.graph.rules.VehicleProfile;
import org.robustroute.robustness.Vehicle;

/** Reads a vehicle from {@code config/vehicles/NAME.yaml} or a YAML file, validating every field. */
public final class VehicleLoader {
    /** The vehicle used when none is named. */
    public static final String DEFAULT = "radar-truck";

    private VehicleLoader() {
    }

    /**
     * @param nameOrPath a name of {@code config/vehicles/} (for example {@code radar-truck}) or a file path
     * @throws DataException naming the file, field and allowed range when a value is missing or out of range
     */
    public static Vehicle load(ConfigSource source, String nameOrPath) {
        ConfigNode n = ConfigFiles.open(source, "vehicles", nameOrPath, "vehicle");
        return read(n, ConfigFiles.baseName(nameOrPath), AccessConfig.load(source));
    }

    static Vehicle read(ConfigNode n, String defaultName, AccessConfig access) {
        n.allowOnly("name", "kind", "mass_kg", "axles", "axle_loads_kg", "wheels_per_axle", "tyre_radius_m",
                "tyre_width_m", "tyre_pressure_kpa", "tyre_deflection_m", "pressure_model",
                "track_contact_length_m", "track_belt_width_m", "road_wheels_per_track", "track_pitch_m",
                "road_wheel_diameter_m", "vehicle_cone_index_kpa", "width_m", "track_width_m", "height_m",
                "com_height_m", "length_m", "top_speed_kmh", "offroad_speed_kmh", "land_classes",
                "access_categories", "access_permits", "passable_barriers", "military_load_class");
        String name = n.text("name", defaultName);
        Vehicle.Kind kind = n.choice("kind", "wheeled", "tracked").equals("tracked")
                ? Vehicle.Kind.TRACKED : Vehicle.Kind.WHEELED;
        double mass = n.number("mass_kg", 100, 200_000, "kg");
        double[] axleLoads = null;
        int wheels = 0;
        double radius = Double.NaN;
        double tyreWidth = Double.NaN;
        double tyrePressure = Double.NaN;
        double contactLength = Double.NaN;
        double beltWidth = Double.NaN;
        double deflection = Double.NaN;
        int roadWheels = 0;
        double pitch = Double.NaN;
        double roadWheelDiameter = Double.NaN;
        Vehicle.PressureModel model;
        if (kind == Vehicle.Kind.WHEELED) {
            int axles = n.integer("axles", 1, 12, "axles");
            if (n.has("axle_loads_kg")) {
                axleLoads = n.numbers("axle_loads_kg", 1, 100_000, "kg");
                if (axleLoads.length != axles) {
                    throw n.error("axle_loads_kg", "has " + axleLoads.length + " loads but axles is " + axles
                            + "; give one load per axle");
                }
                double sum = 0;
                for (double a : axleLoads) {
                    sum += a;
                }
                if (Math.abs(sum - mass) > 0.01 * mass) {
                    throw n.error("axle_loads_kg", "sums to " + ConfigNode.fmt(sum) + " kg but mass_kg is "
                            + ConfigNode.fmt(mass) + " kg; the loads must add up to the mass (within 1 %)");
                }
            } else {
                axleLoads = new double[axles];
                java.util.Arrays.fill(axleLoads, mass / axles);
            }
            wheels = n.integer("wheels_per_axle", 1, 8, "wheels");
            radius = n.number("tyre_radius_m", 0.1, 2.0, "m");
            tyreWidth = n.number("tyre_width_m", 0.05, 1.5, "m");
            tyrePressure = n.number("tyre_pressure_kpa", 50, 1500, "kPa");
            model = pressureModel(n.choiceOr("pressure_model", "mmp", "mmp", "mellgren", "pca"));
            if (n.has("tyre_deflection_m")) {
                deflection = n.number("tyre_deflection_m", 0.001, radius, "m (at most tyre_radius_m)");
            }
        } else {
            contactLength = n.number("track_contact_length_m", 0.3, 10, "m");
            beltWidth = n.number("track_belt_width_m", 0.1, 2.0, "m");
            model = pressureModel(n.choiceOr("pressure_model", "mmp", "mmp", "nominal"));
            if (model == Vehicle.PressureModel.MMP) {
                roadWheels = n.integer("road_wheels_per_track", 2, 20, "wheels");
                pitch = n.number("track_pitch_m", 0.05, 1, "m");
                roadWheelDiameter = n.number("road_wheel_diameter_m", 0.1, 2, "m");
            }
        }
        double width = n.number("width_m", 0.5, 6, "m");
        double trackWidth = n.number("track_width_m", 0.3, width, "m (at most width_m)", width);
        double height = n.number("height_m", 0.5, 6, "m");
        double com = n.number("com_height_m", 0.1, height, "m (at most height_m)", height / 2);
        double length = n.number("length_m", 0.5, 30, "m");
        double top = n.number("top_speed_kmh", 1, 300, "km/h");
        double offRoad = n.number("offroad_speed_kmh", 1, top, "km/h (at most top_speed_kmh)");
        Map<Integer, Double> classes = new LinkedHashMap<>();
        ConfigNode lc = n.child("land_classes");
        for (String k : lc.keys()) {
            int cls;
            try {
                cls = Integer.parseInt(k.trim());
            } catch (NumberFormatException e) {
                throw new DataException(n.file() + ": field 'land_classes." + k + "' is not a LAS class number"
                        + " (1 .. 255)");
            }
            if (cls < 1 || cls > 255) {
                throw new DataException(n.file() + ": field 'land_classes." + k + "' is not a LAS class number"
                        + " (1 .. 255)");
            }
            if (cls == LasClass.BUILDING) {
                throw new DataException(n.file() + ": field 'land_classes.6' lists buildings, which no vehicle"
                        + " can drive through; remove it");
            }
            classes.put(cls, lc.number(k, 0.01, 1, "(speed factor)"));
        }
        VehicleProfile rules = roadRules(n, name, mass, axleLoads, height, width, length, access);
        return new Vehicle(name, kind, mass, axleLoads, wheels, radius, tyreWidth, tyrePressure, contactLength,
                beltWidth, model, width, trackWidth, height, com, length, top, offRoad, classes, deflection,
                roadWheels, pitch, roadWheelDiameter, n.number("vehicle_cone_index_kpa", 10, 5000, "kPa", Double.NaN),
                rules);
    }

    /**
     * The road-rule profile: {@code access_categories} (default [hgv, goods]; checked against config/access.yaml),
     * {@code access_permits} (private, agricultural, forestry, emergency; none by default),
     * {@code passable_barriers} beyond the passable ones of config/access.yaml, and the optional
     * {@code military_load_class}.
     */
    private static VehicleProfile roadRules(ConfigNode n, String name, double massKg, double[] axleLoadsKg,
                                            double height, double width, double length, AccessConfig access) {
        List<String> categories = n.has("access_categories") ? n.words("access_categories")
                : List.of("hgv", "goods");
        if (categories.isEmpty()) {
            throw n.error("access_categories", "is empty; name the OSM access categories the vehicle counts as,"
                    + " for example [hgv, goods]");
        }
        for (String c : categories) {
            if (!access.isCategory(c)) {
                throw n.error("access_categories", "names '" + c + "', which is no category of config/access.yaml ("
                        + String.join(", ", access.categories()) + ")");
            }
        }
        Set<AccessValue> permits = EnumSet.noneOf(AccessValue.class);
        for (String p : n.words("access_permits")) {
            AccessValue v = AccessValue.parse(p);
            if (v != AccessValue.PRIVATE && v != AccessValue.AGRICULTURAL && v != AccessValue.FORESTRY
                    && v != AccessValue.EMERGENCY) {
                throw n.error("access_permits", "names '" + p + "'; allowed permits: private, agricultural,"
                        + " forestry, emergency");
            }
            permits.add(v);
        }
        double heaviestAxleKg = massKg;
        if (axleLoadsKg != null) {
            heaviestAxleKg = 0;
            for (double a : axleLoadsKg) {
                heaviestAxleKg = Math.max(heaviestAxleKg, a);
            }
        }
        double mlc = n.number("military_load_class", 1, 150, "(STANAG 2021 class)", Double.NaN);
        return access.profile(name, massKg / 1000, heaviestAxleKg / 1000, height, width, length, mlc, categories,
                permits, new HashSet<>(n.words("passable_barriers")));
    }

    private static Vehicle.PressureModel pressureModel(String name) {
        return Vehicle.PressureModel.valueOf(name.toUpperCase(java.util.Locale.ROOT));
    }
}
