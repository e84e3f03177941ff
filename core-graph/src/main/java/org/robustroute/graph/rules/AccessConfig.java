package org.robustroute.graph.rules;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.EnumSet;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.config.ConfigFiles;
import org.robustroute.graph.config.ConfigNode;

/**
 * The rules of {@code config/access.yaml}: the access tag hierarchy, which limit tags bind which categories, the
 * legal default height and which barriers are passable. Immutable.
 */
public final class AccessConfig {
    /** The file under the config directory. */
    public static final String FILE = "access.yaml";

    private final Map<String, String> parent;
    private final Map<LimitKind, Set<String>> limitCategories;
    private final double defaultHeightM;
    private final Set<String> passable;
    private final Set<String> closed;
    private final boolean unknownPassable;

    private AccessConfig(Map<String, String> parent, Map<LimitKind, Set<String>> limitCategories,
                         double defaultHeightM, Set<String> passable, Set<String> closed, boolean unknownPassable) {
        this.parent = parent;
        this.limitCategories = limitCategories;
        this.defaultHeightM = defaultHeightM;
        this.passable = passable;
        this.closed = closed;
        this.unknownPassable = unknownPassable;
    }

    /** @return the rules of the packaged defaults */
    public static AccessConfig load() {
        return load(ConfigSource.defaults());
    }

    /** @throws DataException naming the file and field when a value is missing or wrong */
    public static AccessConfig load(ConfigSource source) {
        ConfigNode n = ConfigFiles.open(source, FILE);
        n.allowOnly("categories", "limits", "maxheight_default_m", "barriers");
        ConfigNode cats = n.child("categories");
        Map<String, String> parent = new LinkedHashMap<>();
        for (String c : cats.keys()) {
            parent.put(c, cats.text(c, ""));
        }
        for (Map.Entry<String, String> e : parent.entrySet()) {
            String p = e.getValue();
            if (!p.isEmpty() && !parent.containsKey(p)) {
                throw cats.error(e.getKey(), "falls back to '" + p + "', which is no category of this list");
            }
            Set<String> seen = new HashSet<>();
            for (String c = e.getKey(); !c.isEmpty(); c = parent.get(c)) {
                if (!seen.add(c)) {
                    throw cats.error(e.getKey(), "falls back to itself through " + seen + "; the chain must end");
                }
            }
        }
        ConfigNode lim = n.child("limits");
        Map<LimitKind, Set<String>> limits = new EnumMap<>(LimitKind.class);
        for (String k : lim.keys()) {
            LimitKind kind = LimitKind.fromKey(k);
            if (kind == null) {
                throw lim.error(k, "is no limit tag RobustRoute reads; known: " + knownLimits());
            }
            Set<String> c = new LinkedHashSet<>(lim.words(k));
            for (String cat : c) {
                if (!parent.containsKey(cat)) {
                    throw lim.error(k, "names category '" + cat + "', which is not under 'categories'");
                }
            }
            limits.put(kind, c);
        }
        double height = n.number("maxheight_default_m", 1, 10, "m");
        ConfigNode b = n.child("barriers");
        b.allowOnly("passable", "closed", "unknown_passable");
        Set<String> passable = new HashSet<>(b.words("passable"));
        Set<String> closed = new HashSet<>(b.words("closed"));
        for (String t : passable) {
            if (closed.contains(t)) {
                throw b.error("closed", "lists '" + t + "', which 'passable' lists too; name it once");
            }
        }
        boolean unknown = "true".equals(b.choiceOr("unknown_passable", "false", "true", "false"));
        return new AccessConfig(parent, limits, height, passable, closed, unknown);
    }

    private static String knownLimits() {
        List<String> k = new ArrayList<>();
        for (LimitKind l : LimitKind.values()) {
            k.add(l.key());
        }
        return String.join(", ", k);
    }

    /** @return true for an access tag of the hierarchy, such as {@code hgv} */
    public boolean isCategory(String tag) {
        return parent.containsKey(tag);
    }

    /** @return the access tags of the hierarchy, in file order */
    public Set<String> categories() {
        return parent.keySet();
    }

    /** @return the legal default height, metres ({@code maxheight=default}) */
    public double defaultHeightM() {
        return defaultHeightM;
    }

    /** @return true when the barrier type is listed as passable or as closed */
    public boolean knowsBarrier(String type) {
        return passable.contains(type) || closed.contains(type);
    }

    /**
     * Builds the profile of a vehicle.
     *
     * @param categories the categories it counts as, most specific first (each must be under {@code categories})
     * @param permits    the permits it holds
     * @param barriers   barrier types it passes beyond the passable ones of the config
     * @throws IllegalArgumentException naming a category that is not in the hierarchy
     */
    public VehicleProfile profile(String name, double massT, double axleLoadT, double heightM, double widthM,
                                  double lengthM, double militaryClass, List<String> categories,
                                  Set<AccessValue> permits, Set<String> barriers) {
        List<String> chain = new ArrayList<>();
        for (AccessValue p : permits) {
            if (parent.containsKey(p.osm())) {
                chain.add(p.osm());
            }
        }
        // the listed categories first, then their more general tags, nearest first
        List<String> frontier = new ArrayList<>(categories);
        for (String c : categories) {
            if (!parent.containsKey(c)) {
                throw new IllegalArgumentException("'" + c + "' is no access category of config/access.yaml; known: "
                        + String.join(", ", parent.keySet()));
            }
        }
        while (!frontier.isEmpty()) {
            List<String> next = new ArrayList<>();
            for (String c : frontier) {
                if (!chain.contains(c)) {
                    chain.add(c);
                }
                String p = parent.get(c);
                if (!p.isEmpty()) {
                    next.add(p);
                }
            }
            frontier = next;
        }
        // a more general tag must come after every tag that falls back to it
        chain.sort((x, y) -> Integer.compare(depthRank(chain, x), depthRank(chain, y)));
        Set<LimitKind> binding = EnumSet.noneOf(LimitKind.class);
        for (Map.Entry<LimitKind, Set<String>> e : limitCategories.entrySet()) {
            for (String c : e.getValue()) {
                if (chain.contains(c)) {
                    binding.add(e.getKey());
                }
            }
        }
        Set<String> pass = new HashSet<>(passable);
        pass.addAll(barriers);
        return new VehicleProfile(this, name, massT, axleLoadT, heightM, widthM, lengthM, militaryClass, chain, permits,
                pass, binding);
    }

    /** Orders a tag after all its descendants in the chain while keeping the given order otherwise. */
    private int depthRank(List<String> chain, String tag) {
        int rank = chain.indexOf(tag);
        for (String c : chain) {
            for (String p = parent.get(c); p != null && !p.isEmpty(); p = parent.get(p)) {
                if (p.equals(tag)) {
                    rank = Math.max(rank, chain.indexOf(c) + chain.size());
                }
            }
        }
        return rank;
    }

    /** @return true when a barrier type without access tags is passable for the profile */
    public boolean barrierPassable(String type, VehicleProfile v) {
        if (v.passableBarriers().contains(type)) {
            return true;
        }
        return !closed.contains(type) && unknownPassable;
    }
}
