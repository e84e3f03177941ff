package org.robustroute.graph.osm;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.openstreetmap.osmosis.core.domain.v0_6.EntityType;
import org.openstreetmap.osmosis.core.domain.v0_6.Relation;
import org.openstreetmap.osmosis.core.domain.v0_6.RelationMember;
import org.openstreetmap.osmosis.core.domain.v0_6.Tag;

/**
 * A {@code type=restriction} relation as read from the file (wiki.openstreetmap.org/wiki/Relation:restriction):
 * from way(s), a via node or via way(s), to way(s), the restriction ({@code no_left_turn}, {@code only_straight_on},
 * ...), the category of a {@code restriction:CAT} form and the {@code except} categories.
 *
 * @param id       relation id
 * @param type     the restriction value, for example {@code no_left_turn}
 * @param only     true for {@code only_*}, false for {@code no_*}
 * @param category the category of {@code restriction:hgv} and the like, null for plain {@code restriction}
 * @param except   categories of {@code except=*}
 * @param from     from way ids
 * @param viaNode  the via node id, or 0 with via ways
 * @param viaWays  via way ids in member order, empty with a via node
 * @param to       to way ids
 */
record RestrictionRelation(long id, String type, boolean only, String category, List<String> except,
                           List<Long> from, long viaNode, List<Long> viaWays, List<Long> to) {

    /**
     * @param tags the relation's tags
     * @return the restriction, or null when the relation is no restriction; throws nothing: a malformed
     * restriction is counted and warned, naming the relation
     */
    static RestrictionRelation read(Relation r, Map<String, String> tags, RuleCounts counts, ImportWarnings warn) {
        if (!"restriction".equals(tags.get("type"))) {
            return null;
        }
        String type = null;
        String category = null;
        for (Map.Entry<String, String> t : tags.entrySet()) {
            if (t.getKey().equals("restriction")) {
                type = t.getValue();
            } else if (t.getKey().startsWith("restriction:") && !t.getKey().equals("restriction:conditional")) {
                type = t.getValue();
                category = t.getKey().substring("restriction:".length());
            }
        }
        if (tags.containsKey("restriction:conditional") || tags.containsKey("day_on")
                || tags.containsKey("hour_on")) {
            counts.add("not_understood.conditional_restriction");
            warn.warn("relation " + r.getId() + ": the restriction holds at certain times only (restriction:conditional,"
                    + " day_on, hour_on); RobustRoute applies it always");
            if (type == null) {
                type = tags.get("restriction:conditional").split("@")[0].trim();
            }
        }
        if (type == null) {
            return malformed(r, "has no restriction tag", counts, warn);
        }
        type = type.trim().toLowerCase(Locale.ROOT);
        boolean only = type.startsWith("only_");
        if (!only && !type.startsWith("no_")) {
            return malformed(r, "restriction='" + type + "' is neither no_* nor only_*", counts, warn);
        }
        List<String> except = new ArrayList<>();
        String ex = tags.get("except");
        if (ex != null) {
            for (String e : ex.split(";")) {
                if (!e.isBlank()) {
                    except.add(e.trim());
                }
            }
        }
        List<Long> from = new ArrayList<>();
        List<Long> to = new ArrayList<>();
        List<Long> viaWays = new ArrayList<>();
        long viaNode = 0;
        int viaNodes = 0;
        for (RelationMember m : r.getMembers()) {
            String role = m.getMemberRole();
            boolean way = m.getMemberType() == EntityType.Way;
            if ("from".equals(role) && way) {
                from.add(m.getMemberId());
            } else if ("to".equals(role) && way) {
                to.add(m.getMemberId());
            } else if ("via".equals(role) && way) {
                viaWays.add(m.getMemberId());
            } else if ("via".equals(role) && m.getMemberType() == EntityType.Node) {
                viaNode = m.getMemberId();
                viaNodes++;
            }
        }
        if (from.isEmpty() || to.isEmpty()) {
            return malformed(r, "lacks a from or to way", counts, warn);
        }
        if (viaNodes + (viaWays.isEmpty() ? 0 : 1) != 1 || viaNodes > 1) {
            return malformed(r, "needs exactly one via node or one or more via ways", counts, warn);
        }
        counts.add("restriction.read");
        return new RestrictionRelation(r.getId(), type, only, category, except, from, viaNode, viaWays, to);
    }

    private static RestrictionRelation malformed(Relation r, String why, RuleCounts counts, ImportWarnings warn) {
        counts.add("restriction.malformed");
        warn.warn("relation " + r.getId() + ": turn restriction " + why + "; it is left out");
        return null;
    }

    /** @return the relation's tags as a map */
    static Map<String, String> tags(Relation r) {
        Map<String, String> m = new java.util.HashMap<>();
        for (Tag t : r.getTags()) {
            m.put(t.getKey(), t.getValue());
        }
        return m;
    }
}
