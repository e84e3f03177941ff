package org.robustroute.graph.alt;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;
import java.io.IOException;
import java.io.InputStream;
import java.util.Iterator;
import java.util.Locale;
import java.util.Set;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;

/** Reads {@link AlternativeParams} from {@code config/alternatives.yaml}, every field required and validated. */
public final class AlternativeConfig {
    /** The file name inside the config directory. */
    public static final String FILE = "alternatives.yaml";
    private static final Set<String> FIELDS = Set.of("max_stretch", "max_share", "local_optimality", "max_routes",
            "corridor_cell_m", "ranking", "max_candidate_checks", "require_local_optimality", "max_local_searches");

    private AlternativeConfig() {
    }

    /** @return the parameters of the config source */
    public static AlternativeParams load(ConfigSource source) {
        String where = source.describe(FILE);
        JsonNode root;
        try (InputStream in = source.open(FILE)) {
            root = new ObjectMapper(new YAMLFactory()).readTree(in);
        } catch (IOException e) {
            throw new DataException(where + ": not valid YAML: " + e.getMessage(), e);
        }
        if (root == null || !root.isObject()) {
            throw new DataException(where + ": expected a mapping of settings");
        }
        for (Iterator<String> it = root.fieldNames(); it.hasNext(); ) {
            String f = it.next();
            if (!FIELDS.contains(f)) {
                throw new DataException(where + ": unknown field '" + f + "'; known fields are " + FIELDS);
            }
        }
        String ranking = field(root, "ranking", where).asText().toUpperCase(Locale.ROOT);
        AlternativeParams.Ranking r;
        try {
            r = AlternativeParams.Ranking.valueOf(ranking);
        } catch (IllegalArgumentException e) {
            throw new DataException(where + ": field 'ranking' must be plateau or cost, got '"
                    + field(root, "ranking", where).asText() + "'");
        }
        JsonNode req = field(root, "require_local_optimality", where);
        if (!req.isBoolean()) {
            throw new DataException(where + ": field 'require_local_optimality' must be true or false");
        }
        try {
            return new AlternativeParams(number(root, "max_stretch", where), number(root, "max_share", where),
                    number(root, "local_optimality", where), whole(root, "max_routes", where),
                    number(root, "corridor_cell_m", where), r, whole(root, "max_candidate_checks", where),
                    req.asBoolean(), whole(root, "max_local_searches", where));
        } catch (IllegalArgumentException e) {
            throw new DataException(where + ": " + e.getMessage());
        }
    }

    private static JsonNode field(JsonNode root, String name, String where) {
        JsonNode n = root.get(name);
        if (n == null || n.isNull()) {
            throw new DataException(where + ": field '" + name + "' is missing");
        }
        return n;
    }

    private static double number(JsonNode root, String name, String where) {
        JsonNode n = field(root, name, where);
        if (!n.isNumber()) {
            throw new DataException(where + ": field '" + name + "' must be a number, got '" + n.asText() + "'");
        }
        return n.asDouble();
    }

    private static int whole(JsonNode root, String name, String where) {
        JsonNode n = field(root, name, where);
        if (!n.isInt()) {
            throw new DataException(where + ": field '" + name + "' must be a whole number, got '" + n.asText()
                    + "'");
        }
        return n.asInt();
    }
}
