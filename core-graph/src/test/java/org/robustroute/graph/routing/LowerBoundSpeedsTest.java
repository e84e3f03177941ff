package org.robustroute.graph.routing;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.EnumMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.RoadSpeeds;

/** The per-edge lower bound of the landmark metric. */
class LowerBoundSpeedsTest {
    private static RoadSpeeds trackAt(double kmh) {
        Map<RoadClass, Double> m = new EnumMap<>(RoadClass.class);
        for (RoadClass c : RoadClass.values()) {
            if (c != RoadClass.NONE) {
                m.put(c, 50.0);
            }
        }
        m.put(RoadClass.TRACK, kmh);
        return new RoadSpeeds(m, Map.of());
    }

    /** 0 -> 1 a 1,000 m track without a legal speed, 1 -> 2 a 1,000 m terrain edge, 2 -> 0 a road at 30 km/h. */
    private static Graph threeEdges() {
        GraphBuilder b = new GraphBuilder();
        b.addNode(50.0, 11.5, Float.NaN, NodeKind.ROAD);
        b.addNode(50.009, 11.5, Float.NaN, NodeKind.ROAD);
        b.addNode(50.009, 11.51, Float.NaN, NodeKind.TERRAIN);
        EdgeAttributes a = new EdgeAttributes();
        a.kind = EdgeKind.ROAD;
        a.roadClass = RoadClass.TRACK;
        a.lengthM = 1000;
        b.addEdge(0, 1, a, null);
        a.reset();
        a.kind = EdgeKind.TERRAIN;
        a.roadClass = RoadClass.NONE;
        a.lengthM = 1000;
        b.addEdge(1, 2, a, null);
        a.reset();
        a.kind = EdgeKind.ROAD;
        a.roadClass = RoadClass.PRIMARY;
        a.speedKmh = 30;
        a.lengthM = 1000;
        b.addEdge(2, 0, a, null);
        return b.build();
    }

    @Test
    void roadsWithoutLegalSpeedCountAtTheirClassSpeedTerrainAtTheOffRoadBound() {
        Graph g = threeEdges();
        LowerBoundSpeeds b = LowerBoundSpeeds.of(90, 36, trackAt(15));
        int track = g.findEdge(0, 1);
        int terrain = g.findEdge(1, 2);
        int legal = g.findEdge(2, 0);
        // 1,000 m at 15 km/h = 240,000 ms, less the millisecond of slack
        assertThat(b.boundMs(g, track)).isEqualTo(239_998);
        // 1,000 m at 36 km/h = 100,000 ms
        assertThat(b.boundMs(g, terrain)).isEqualTo(99_998);
        // 1,000 m at the legal 30 km/h = 120,000 ms
        assertThat(b.boundMs(g, legal)).isEqualTo(119_998);
    }

    @Test
    void aWeightingWithFasterTracksIsNotAdmitted() {
        Graph g = threeEdges();
        Landmarks l = Landmarks.compute(g, LowerBoundSpeeds.of(90, 36, trackAt(15)), 2, null);
        assertThat(l.admits(new FastestWeighting(g, trackAt(15), 90, 36))).isTrue();
        assertThat(l.admits(new FastestWeighting(g, trackAt(20), 90, 36))).isFalse();
        assertThat(l.admits(new FastestWeighting(g, trackAt(15), 90, 40))).isFalse();
    }

    @Test
    void terrainCountsAtTheBoundOfItsLandClass() {
        Graph g = threeEdges();
        int terrain = g.findEdge(1, 2);
        // the terrain edge has no class (0): it counts as unclassified (1), here bounded at 18 km/h
        LowerBoundSpeeds b = LowerBoundSpeeds.of(90, 36, trackAt(15), Map.of(1, 18.0, 3, 30.0));
        assertThat(b.boundMs(g, terrain)).isEqualTo(199_998);
        assertThat(b.landKmh(3)).isEqualTo(30.0);
        assertThat(b.landKmh(2)).isEqualTo(36.0);
        Landmarks l = Landmarks.compute(g, b, 2, null);
        assertThat(l.admits(new FastestWeighting(g, trackAt(15), 90, 18))).isTrue();
        assertThat(l.admits(new FastestWeighting(g, trackAt(15), 90, 20))).isFalse();
        assertThat(LowerBoundSpeeds.parseLandKmh(b.landKmhText())).containsExactly(Map.entry(1, 18.0),
                Map.entry(3, 30.0));
    }

    @Test
    void classSpeedsSurviveTheirTextForm() {
        LowerBoundSpeeds b = LowerBoundSpeeds.of(90, 35, trackAt(15));
        assertThat(new LowerBoundSpeeds(90, 35, LowerBoundSpeeds.parseClassKmh(b.classKmhText()))).isEqualTo(b);
        assertThat(LowerBoundSpeeds.parseClassKmh("1,x")).isNull();
    }
}
