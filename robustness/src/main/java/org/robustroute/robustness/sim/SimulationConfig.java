package org.robustroute.robustness.sim;

import java.util.Arrays;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.config.ConfigFiles;
import org.robustroute.graph.config.ConfigNode;

/**
 * Reads the simulation defaults from {@code config/simulation.yaml}, with errors naming the file and the field;
 * the ranges are those of {@link SimulationSettings}, so the file and the command line give the same message.
 */
public final class SimulationConfig {
    /** The file name inside the config directory. */
    public static final String FILE = "simulation.yaml";

    private SimulationConfig() {
    }

    /** @return the defaults from the source, validated; the fast method */
    public static SimulationSettings load(ConfigSource source) {
        ConfigNode n = ConfigFiles.open(source, FILE);
        n.allowOnly("spacing_m", "random_points", "random_seed", "radius_m", "tolerance_min", "model", "threads",
                "merge_runs", "histogram_bins", "confidence_z");
        PenaltyModel model = PenaltyModel.parse(n.choice("model",
                Arrays.stream(PenaltyModel.values()).map(PenaltyModel::cliName).toArray(String[]::new)));
        try {
            return new SimulationSettings(n.number("spacing_m"), n.integer("random_points"),
                    (long) n.number("random_seed"), n.number("radius_m"), n.number("tolerance_min") * 60, model,
                    n.integer("threads"), n.flag("merge_runs"), n.integer("histogram_bins"), n.number("confidence_z"),
                    DetourMethod.FAST);
        } catch (IllegalArgumentException e) {
            throw new DataException(n.file() + ": " + e.getMessage());
        }
    }
}
