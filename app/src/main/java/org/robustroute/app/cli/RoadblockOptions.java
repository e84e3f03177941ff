package org.robustroute.app.cli;

import org.robustroute.graph.DataException;
import org.robustroute.robustness.sim.PenaltyModel;
import org.robustroute.robustness.sim.SimulationSettings;
import picocli.CommandLine.Option;

/**
 * The {@code --spacing}, {@code --radius} and {@code --model} options of the roadblock simulation; each left out
 * keeps the value of {@code config/simulation.yaml} (or the command's own default for the spacing).
 */
public final class RoadblockOptions {
    @Range(min = 1, max = 100_000, unit = "m")
    @Option(names = "--spacing", paramLabel = "M", description = "metres between equidistant roadblock points along "
            + "a route (1 .. 100000 m; default: spacing_m of config/simulation.yaml; bench simulate: 25)")
    Double spacingM;

    @Range(min = 0, max = 10_000, unit = "m")
    @Option(names = "--radius", paramLabel = "M", description = "roadblock radius, metres (0 .. 10000 m;"
            + " default: radius_m of "
            + "config/simulation.yaml)")
    Double radiusM;

    @Option(names = "--model", paramLabel = "MODEL", description = "discovered (re-plan at the block) or known (known"
            + " before departure) (default: model of config/simulation.yaml)")
    String model;

    /** @return the spacing given, metres, or null */
    public Double spacingM() {
        return spacingM;
    }

    /**
     * @return the settings with the given radius and model (not the spacing, which the command applies, since it
     * competes with random sampling)
     * @throws DataException naming the option when a value is out of range
     */
    public SimulationSettings applyRadiusAndModel(SimulationSettings s) {
        try {
            if (radiusM != null) {
                s = s.withRadius(radiusM);
            }
            if (model != null) {
                s = s.withModel(PenaltyModel.parse(model));
            }
            return s;
        } catch (IllegalArgumentException e) {
            throw new DataException(e.getMessage());
        }
    }
}
