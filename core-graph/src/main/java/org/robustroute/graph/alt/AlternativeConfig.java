package org.robustroute.graph.alt;

import java.util.Locale;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.config.ConfigFiles;
import org.robustroute.graph.config.ConfigNode;

/**
 * Reads {@link AlternativeParams} from {@code config/alternatives.yaml}, every field required; the ranges are
 * those of the {@link AlternativeParams} constructor, so the file and the command line give the same message.
 */
public final class AlternativeConfig {
    /** The file name inside the config directory. */
    public static final String FILE = "alternatives.yaml";

    private AlternativeConfig() {
    }

    /** @return the parameters of the config source */
    public static AlternativeParams load(ConfigSource source) {
        ConfigNode n = ConfigFiles.open(source, FILE);
        n.allowOnly("max_stretch", "max_share", "local_optimality", "max_routes", "corridor_cell_m", "ranking",
                "max_candidate_checks", "require_local_optimality", "max_local_searches");
        AlternativeParams.Ranking ranking = AlternativeParams.Ranking.valueOf(
                n.choice("ranking", "plateau", "cost").toUpperCase(Locale.ROOT));
        try {
            return new AlternativeParams(n.number("max_stretch"), n.number("max_share"),
                    n.number("local_optimality"), n.integer("max_routes"), n.number("corridor_cell_m"), ranking,
                    n.integer("max_candidate_checks"), n.flag("require_local_optimality"),
                    n.integer("max_local_searches"));
        } catch (IllegalArgumentException e) {
            throw new DataException(n.file() + ": " + e.getMessage());
        }
    }
}
