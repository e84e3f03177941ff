package org.robustroute.graph.osm;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.robustroute.graph.rules.AccessConfig;
import org.robustroute.graph.rules.AccessValue;
import org.robustroute.graph.rules.Condition;
import org.robustroute.graph.rules.LimitKind;
import org.robustroute.graph.rules.LimitParser;
import org.robustroute.graph.rules.RoadRules;

/**
 * Reads the road rules of OSM tags into rule items: the limits of a way ({@code maxweight} ... in every unit form,
 * and their {@code :conditional} forms that depend only on the vehicle), its access tags (the categories of
 * {@code config/access.yaml} and their {@code :conditional} forms), and the barrier of a node with its access
 * tags. Nothing is refused silently: a value that cannot be read is counted and warned, and a limit that cannot
 * be read stays on the way as a {@link RoadRules#LIMIT_UNREAD} item so a route over it warns.
 */
final class RuleTags {
    private final AccessConfig config;
    private final RoadRules.Builder table;
    private final RuleCounts counts;
    private final ImportWarnings warnings;

    RuleTags(AccessConfig config, RoadRules.Builder table, RuleCounts counts, ImportWarnings warnings) {
        this.config = config;
        this.table = table;
        this.counts = counts;
        this.warnings = warnings;
    }

    /**
     * @return true when no vehicle, with whatever permit, may use the way: the general {@code access} tag says no
     * and so does every more specific access tag present ({@code hgv=no} alone leaves the way to cars)
     */
    boolean closedToAll(Map<String, String> tags) {
        if (AccessValue.parse(tags.get("access")) != AccessValue.NO) {
            return false;
        }
        for (String c : config.categories()) {
            String v = tags.get(c);
            if (v != null && AccessValue.parse(v) != AccessValue.NO) {
                return false;
            }
        }
        return tags.keySet().stream().noneMatch(k -> k.endsWith(":conditional"));
    }

    /** @return the limit and access items of a way (empty for most ways) */
    List<RoadRules.Item> wayItems(Map<String, String> tags, long wayId) {
        List<RoadRules.Item> items = new ArrayList<>();
        for (LimitKind k : LimitKind.values()) {
            String v = tags.get(k.key());
            if (k == LimitKind.MILITARY_CLASS && v == null) {
                v = tags.get("mlc");
            }
            if (v != null) {
                limit(items, k, v, Condition.NONE, Float.NaN, "way " + wayId);
            }
            String cond = tags.get(k.key() + ":conditional");
            if (cond != null) {
                conditional(items, k.key(), cond, "way " + wayId, k);
            }
        }
        for (String c : config.categories()) {
            String v = tags.get(c);
            if (v != null) {
                access(items, RoadRules.ACCESS, c, v, Condition.NONE, Float.NaN, "way " + wayId);
            }
            String cond = tags.get(c + ":conditional");
            if (cond != null) {
                conditional(items, c, cond, "way " + wayId, null);
            }
        }
        return items;
    }

    /** @return the items of a barrier node: the barrier and its access tags, or an empty list for no barrier */
    List<RoadRules.Item> barrierItems(Map<String, String> tags, long nodeId) {
        List<RoadRules.Item> items = new ArrayList<>();
        String type = tags.get("barrier");
        if (type == null || type.isBlank() || "no".equals(type)) {
            return items;
        }
        type = type.trim();
        counts.add("barrier." + type);
        if (!config.knowsBarrier(type)) {
            counts.add("not_understood.barrier_type");
            warnings.warn("node " + nodeId + ": barrier=" + type + " is in neither list of config/access.yaml"
                    + " barriers; it is treated as unknown_passable says");
        }
        items.add(RoadRules.Item.of(RoadRules.BARRIER, table.string(type), 0, nodeId));
        for (String c : config.categories()) {
            String v = tags.get(c);
            if (v != null) {
                access(items, RoadRules.BARRIER_ACCESS, c, v, Condition.NONE, Float.NaN, "node " + nodeId);
            }
        }
        return items;
    }

    private void limit(List<RoadRules.Item> items, LimitKind k, String raw, byte cond, float condValue,
                       String where) {
        LimitParser.Parsed p = LimitParser.parse(k, raw);
        switch (p.outcome()) {
            case VALUE:
                counts.add("limit." + k.key());
                items.add(new RoadRules.Item(RoadRules.LIMIT, k.ordinal(), (float) p.value(), cond, condValue, 0));
                break;
            case DEFAULT:
                counts.add("limit." + k.key());
                items.add(new RoadRules.Item(RoadRules.LIMIT, k.ordinal(), (float) config.defaultHeightM(), cond,
                        condValue, 0));
                break;
            case BELOW_DEFAULT:
                counts.add("limit." + k.key());
                items.add(new RoadRules.Item(RoadRules.LIMIT_BELOW, k.ordinal(), (float) config.defaultHeightM(), cond,
                        condValue, 0));
                break;
            case NONE:
                break;
            default:
                counts.add("limit_unreadable." + k.key());
                warnings.warn(where + ": " + k.key() + "='" + raw + "' is not a readable limit (units "
                        + (k.unit() == LimitKind.Unit.METRES ? "m, ft, in, 12'6\"" : "t, kg, lbs, st")
                        + "); routes over it are warned");
                items.add(new RoadRules.Item(RoadRules.LIMIT_UNREAD, k.ordinal(), Float.NaN, cond, condValue, 0));
                break;
        }
    }

    private void access(List<RoadRules.Item> items, byte type, String tag, String raw, byte cond, float condValue,
                        String where) {
        AccessValue a = AccessValue.parse(raw);
        if (a == null) {
            counts.add("not_understood.access_value");
            warnings.warn(where + ": " + tag + "='" + raw + "' is no access value RobustRoute knows; the tag is"
                    + " ignored");
            return;
        }
        counts.add("access." + tag);
        items.add(new RoadRules.Item(type, table.string(tag), a.ordinal(), cond, condValue, 0));
    }

    /** Reads {@code VALUE @ CONDITION; VALUE @ (CONDITION); ...}: a limit kind, or an access tag when k is null. */
    private void conditional(List<RoadRules.Item> items, String key, String raw, String where, LimitKind k) {
        for (String part : splitTopLevel(raw)) {
            int at = part.indexOf('@');
            if (at < 0) {
                notUnderstood(key, raw, where);
                continue;
            }
            String value = part.substring(0, at).trim();
            Condition.Parsed c = Condition.parse(part.substring(at + 1).trim());
            if (c == null) {
                notUnderstood(key, raw, where);
                continue;
            }
            if (k != null) {
                limit(items, k, value, c.code(), c.threshold(), where);
            } else {
                access(items, RoadRules.ACCESS, key, value, c.code(), c.threshold(), where);
            }
        }
    }

    private void notUnderstood(String key, String raw, String where) {
        counts.add("not_understood.conditional");
        warnings.warn(where + ": " + key + ":conditional='" + raw + "' depends on a date, time or weather (or is"
                + " not readable); only conditions on the vehicle (weight>7.5) are applied, this one is not");
    }

    /** Splits at semicolons outside parentheses. */
    private static List<String> splitTopLevel(String s) {
        List<String> out = new ArrayList<>();
        int depth = 0;
        int start = 0;
        for (int i = 0; i < s.length(); i++) {
            char ch = s.charAt(i);
            depth += ch == '(' ? 1 : ch == ')' ? -1 : 0;
            if (ch == ';' && depth == 0) {
                out.add(s.substring(start, i).trim());
                start = i + 1;
            }
        }
        out.add(s.substring(start).trim());
        out.removeIf(String::isEmpty);
        return out;
    }
}
