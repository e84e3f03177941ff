package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.Progress;
import org.robustroute.graph.rules.AccessValue;
import org.robustroute.graph.rules.Condition;
import org.robustroute.graph.rules.LimitKind;
import org.robustroute.graph.rules.RoadRules;

/** Every unit form of every limit tag of testdata/osm/rules-units.osm, read into the rule table. */
class RuleTagsTest {
    static final ImportWarnings WARNINGS = new ImportWarnings(100);
    static final OsmRoadReader READER = new OsmRoadReader(RoadConfig.load(), WARNINGS, Progress.NONE);
    static final GraphBuilder B = READER.read(OsmRoadReaderTest.fixture("rules-units.osm"));

    /** @return the items of the first edge of way 600 + i */
    static List<RoadRules.Item> items(int i) {
        for (int e = 0; e < B.edgeCount(); e++) {
            if (B.edgeWayId(e) == 600 + i) {
                return B.rules().items(B.edgeRule(e));
            }
        }
        throw new AssertionError("no edge of way " + (600 + i));
    }

    static void limit(int i, LimitKind k, double value) {
        List<RoadRules.Item> it = items(i);
        assertThat(it).as("way %d", 600 + i).hasSize(1);
        assertThat(it.get(0).type()).as("way %d", 600 + i).isEqualTo(RoadRules.LIMIT);
        assertThat(it.get(0).key()).as("way %d", 600 + i).isEqualTo(k.ordinal());
        assertThat((double) it.get(0).value()).as("way %d", 600 + i).isCloseTo(value, within(1e-4));
    }

    static void unread(int i, LimitKind k) {
        List<RoadRules.Item> it = items(i);
        assertThat(it).as("way %d", 600 + i).containsExactly(
                new RoadRules.Item(RoadRules.LIMIT_UNREAD, k.ordinal(), Float.NaN, Condition.NONE, Float.NaN, 0));
    }

    @Test
    void massesInTonnesKilogramsPoundsAndShortTons() {
        limit(0, LimitKind.MAXWEIGHT, 7.5);
        limit(1, LimitKind.MAXWEIGHT, 7.5);
        limit(2, LimitKind.MAXWEIGHT, 7.5);
        limit(3, LimitKind.MAXWEIGHT, 7.257478);      // 16000 lbs
        limit(4, LimitKind.MAXWEIGHT, 7.257478);      // 8 short tons
        limit(5, LimitKind.MAXWEIGHT, 7.5);           // decimal comma
        assertThat(items(6)).as("none: no limit").isEmpty();
        unread(7, LimitKind.MAXWEIGHT);
        limit(8, LimitKind.MAXWEIGHTRATING, 12);
        limit(9, LimitKind.MAXAXLELOAD, 10);
        limit(10, LimitKind.MAXAXLELOAD, 10);
        limit(11, LimitKind.MAXWEIGHT_HGV, 3.5);
        limit(12, LimitKind.BRIDGE_MAXWEIGHT, 30);
        limit(13, LimitKind.MILITARY_CLASS, 40);
        limit(14, LimitKind.MILITARY_CLASS, 50);       // mlc=MLC 50
    }

    @Test
    void lengthsInMetresFeetAndInches() {
        limit(15, LimitKind.MAXHEIGHT, 3.2);
        limit(16, LimitKind.MAXHEIGHT, 3.2);
        limit(17, LimitKind.MAXHEIGHT, 3.2004);        // 10'6"
        limit(18, LimitKind.MAXHEIGHT, 3.2004);        // 10 ft 6 in
        limit(19, LimitKind.MAXHEIGHT, 3.2004);        // 126 in
        limit(20, LimitKind.MAXHEIGHT, 3.048);         // 10 ft
        limit(21, LimitKind.MAXHEIGHT, 4.0);           // default: config/access.yaml maxheight_default_m
        assertThat(items(22)).containsExactly(new RoadRules.Item(RoadRules.LIMIT_BELOW,
                LimitKind.MAXHEIGHT.ordinal(), 4f, Condition.NONE, Float.NaN, 0));
        unread(23, LimitKind.MAXHEIGHT);
        limit(24, LimitKind.MAXWIDTH, 2.5);
        limit(25, LimitKind.MAXWIDTH, 2.4892);         // 8'2"
        limit(26, LimitKind.MAXLENGTH, 12);
        limit(27, LimitKind.MAXLENGTH, 12.192);        // 40 ft
    }

    @Test
    void conditionalFormsOnTheVehicleAreKeptAndTheOthersCounted() {
        RoadRules.Item hgv = items(28).get(0);
        assertThat(hgv.type()).isEqualTo(RoadRules.ACCESS);
        assertThat(B.rules().string(hgv.key())).isEqualTo("hgv");
        assertThat(hgv.value()).isEqualTo((float) AccessValue.NO.ordinal());
        assertThat(hgv.cond()).isEqualTo(Condition.WEIGHT);
        assertThat(hgv.condValue()).isEqualTo(7.5f);
        assertThat(items(29)).as("a time condition cannot be evaluated without a date").isEmpty();
        RoadRules.Item h = items(30).get(0);
        assertThat(h.cond()).isEqualTo(Condition.LENGTH);
        assertThat(h.value()).isEqualTo(3f);
        assertThat(READER.ruleCounts().get("not_understood.conditional")).isEqualTo(1);
        assertThat(READER.ruleCounts().get("limit_unreadable.maxweight")).isEqualTo(1);
        assertThat(READER.ruleCounts().get("limit_unreadable.maxheight")).isEqualTo(1);
        assertThat(WARNINGS.first()).contains("way 607: maxweight='heavy' is not a readable limit (units t, kg, lbs,"
                + " st); routes over it are warned");
    }

    @Test
    void malformedTurnRestrictionsAreCountedAndNamedAndTimedOnesAppliedAlways() {
        assertThat(READER.ruleCounts().get("restriction.malformed")).isEqualTo(3);
        assertThat(READER.ruleCounts().get("restriction.read")).isEqualTo(1);
        assertThat(READER.ruleCounts().get("not_understood.conditional_restriction")).isEqualTo(1);
        assertThat(WARNINGS.first()).contains(
                "relation 951: turn restriction lacks a from or to way; it is left out",
                "relation 952: turn restriction restriction='give_way' is neither no_* nor only_*; it is left out",
                "relation 953: turn restriction needs exactly one via node or one or more via ways; it is left out",
                "relation 954: the restriction holds at certain times only (restriction:conditional, day_on, hour_on);"
                        + " RobustRoute applies it always");
        assertThat(READER.restrictions()).singleElement().satisfies(r -> {
            assertThat(r.id()).isEqualTo(954);
            assertThat(r.type()).isEqualTo("no_left_turn");
        });
    }
}
