package org.robustroute.app.export;

import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.Surface;
import org.robustroute.graph.Weighting;

/** A small graph with every kind of attribute, and a weighting that forbids one edge. */
final class ExportFixtures {
    /** A name that needs escaping in JSON and XML, with letters outside ASCII. */
    static final String TRICKY_NAME = "B 2 \"Bayreuther\" Straße <Süd> & Co \\ \u0001";

    private ExportFixtures() {
    }

    /*
     *  0 ==bridge== 1 ---- 2        0-1 primary bridge both ways (with one inner point), 1-2 residential one way,
     *                      :        2..3 terrain edge (grass), no elevation at 3
     *                      3
     */
    static Graph graph() {
        GraphBuilder b = new GraphBuilder();
        b.addNode(49.9600, 11.5700, 350f, NodeKind.ROAD);
        b.addNode(49.9600, 11.5800, 352f, NodeKind.ROAD);
        b.addNode(49.9610, 11.5900, 360f, NodeKind.ROAD);
        b.addNode(49.9590, 11.5900, Float.NaN, NodeKind.TERRAIN);
        EdgeAttributes a = new EdgeAttributes();
        a.roadClass = RoadClass.PRIMARY;
        a.speedKmh = 50;
        a.grade = 0.0286f;
        a.flags = EdgeFlags.BRIDGE;
        a.osmWayId = 4242L;
        a.name = TRICKY_NAME;
        b.addEdge(0, 1, a, new double[]{49.9602, 11.5750});
        a.grade = -0.0286f;
        b.addEdge(1, 0, a, new double[]{49.9602, 11.5750});
        a.reset();
        a.roadClass = RoadClass.RESIDENTIAL;
        a.flags = EdgeFlags.ONEWAY | EdgeFlags.ROUNDABOUT;
        a.osmWayId = 99L;
        b.addEdge(1, 2, a, null);
        a.reset();
        a.kind = EdgeKind.TERRAIN;
        a.surface = Surface.OFFROAD;
        a.landClass = LasClass.LOW_VEGETATION;
        a.crossSlope = 0.12f;
        b.addEdge(2, 3, a, null);
        return b.build();
    }

    /** @return a side x side grid of road nodes about 100 m apart, joined east and north both ways */
    static Graph grid(int side) {
        GraphBuilder b = new GraphBuilder();
        EdgeAttributes a = new EdgeAttributes();
        for (int i = 0; i < side; i++) {
            for (int k = 0; k < side; k++) {
                b.addNode(49.9 + 0.0009 * i, 11.5 + 0.0014 * k, Float.NaN, NodeKind.ROAD);
            }
        }
        for (int i = 0; i < side; i++) {
            for (int k = 0; k < side; k++) {
                int n = i * side + k;
                if (k + 1 < side) {
                    b.addEdge(n, n + 1, a, null);
                    b.addEdge(n + 1, n, a, null);
                }
                if (i + 1 < side) {
                    b.addEdge(n, n + side, a, null);
                    b.addEdge(n + side, n, a, null);
                }
            }
        }
        return b.build();
    }

    /** 10 m/s everywhere except terrain edges, which are forbidden. */
    static Weighting tenMetresPerSecondNoTerrain(Graph g) {
        return new Weighting() {
            @Override
            public Graph graph() {
                return g;
            }

            @Override
            public double weight(int edge) {
                return g.edgeKind(edge) == EdgeKind.TERRAIN ? Double.POSITIVE_INFINITY : g.length(edge) / 10;
            }

            @Override
            public double minWeightPerMetre() {
                return 0.1;
            }

            @Override
            public String name() {
                return "ten";
            }
        };
    }
}
