package org.robustroute.app.gui;

import java.util.Locale;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.RoutingConfig;

/** Plain fastest routing with the speeds of {@code config/routing.yaml} and {@code config/roads.yaml}. */
public final class FastestWeightingFactory implements WeightingFactory {
    private final RoadSpeeds speeds;
    private final RoutingConfig routing;

    public FastestWeightingFactory(ConfigSource cs) {
        this.speeds = RoadConfig.load(cs);
        this.routing = RoutingConfig.load(cs);
    }

    @Override
    public Weighting create(Graph graph) {
        return new FastestWeighting(graph, speeds, routing.topSpeedKmh(), routing.offRoadSpeedKmh());
    }

    @Override
    public String describe() {
        return String.format(Locale.ROOT, "fastest, top %.0f km/h, off-road %.0f km/h", routing.topSpeedKmh(),
                routing.offRoadSpeedKmh());
    }
}
