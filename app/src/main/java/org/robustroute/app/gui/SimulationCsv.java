package org.robustroute.app.gui;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.robustroute.graph.DataException;
import org.robustroute.graph.util.AtomicFiles;
import org.robustroute.robustness.sim.BlockVerdict;
import org.robustroute.robustness.sim.SampleResult;

/**
 * The simulated roadblocks as CSV, one row per sample point of every route:
 * {@code route,point,lat,lon,along_m,affected,cut,penalty_s} (penalty empty when cut). Written through
 * {@link AtomicFiles}.
 */
public final class SimulationCsv {
    /** The header row. */
    public static final String HEADER = "route,point,lat,lon,along_m,affected,cut,penalty_s";

    private SimulationCsv() {
    }

    /**
     * @throws DataException when a route has no simulation or the file cannot be written, saying what to do
     */
    public static void write(List<PlannedRoute> routes, Path out) {
        StringBuilder sb = new StringBuilder(HEADER).append('\n');
        for (PlannedRoute r : routes) {
            if (r.simulation() == null || r.simulation().source() == null) {
                throw new DataException("route " + r.label() + " has not been simulated: press Simulate first");
            }
            for (SampleResult s : r.simulation().source().samples()) {
                BlockVerdict v = s.verdict();
                sb.append(String.format(Locale.ROOT, "%s,%d,%.7f,%.7f,%.1f,%b,%b,%s%n", r.label(), s.point().index(),
                        s.point().lat(), s.point().lon(), s.point().alongM(), v.affected(), v.cut(),
                        v.cut() ? "" : String.format(Locale.ROOT, "%.2f", v.penalty())));
            }
        }
        byte[] bytes = sb.toString().getBytes(StandardCharsets.UTF_8);
        AtomicFiles.write(out, "simulation CSV", o -> o.write(bytes));
    }
}
