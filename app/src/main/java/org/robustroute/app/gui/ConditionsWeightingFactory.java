package org.robustroute.app.gui;

import java.util.Locale;
import org.robustroute.graph.Graph;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Weighting;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;

/** Routes for the chosen vehicle, weather and threats with the conditions model of the robustness module. */
public final class ConditionsWeightingFactory implements WeightingFactory {
    private final RoadSpeeds speeds;
    private final Conditions conditions;

    public ConditionsWeightingFactory(RoadSpeeds speeds, Conditions conditions) {
        this.speeds = speeds;
        this.conditions = conditions;
    }

    public Conditions conditions() {
        return conditions;
    }

    /** @return the same speeds with other conditions */
    public ConditionsWeightingFactory with(Conditions c) {
        return new ConditionsWeightingFactory(speeds, c);
    }

    @Override
    public Weighting create(Graph graph) {
        return new ConditionsWeighting(graph, speeds, conditions);
    }

    @Override
    public String describe() {
        int threats = conditions.threats().points().size() + conditions.threats().zones().size();
        return String.format(Locale.ROOT, "%s, weather %s (moisture %.0f %%, rain %.0f mm, %.0f C)%s",
                conditions.vehicle().name(), conditions.weather().name(), conditions.weather().seasonMoisturePct(),
                conditions.weather().rain24hMm(), conditions.weather().temperatureC(),
                threats == 0 ? "" : ", " + threats + " threats");
    }
}
