package org.robustroute.app.gui;

import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import java.util.Locale;
import org.robustroute.graph.DataException;
import org.robustroute.robustness.sim.BlockVerdict;
import org.robustroute.robustness.sim.SampleResult;

/**
 * The simulated roadblocks as CSV, one row per sample point of every route:
 * {@code route,point,lat,lon,along_m,affected,cut,penalty_s} (penalty empty when cut). Written to a temporary file
 * and moved into place.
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
        Path abs = out.toAbsolutePath();
        try {
            Path tmp = Files.createTempFile(abs.getParent(), abs.getFileName().toString(), ".tmp");
            try {
                try (Writer w = Files.newBufferedWriter(tmp, StandardCharsets.UTF_8)) {
                    w.write(sb.toString());
                }
                Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            } finally {
                Files.deleteIfExists(tmp);
            }
        } catch (IOException e) {
            throw new DataException("cannot write " + out + ": " + e.getMessage() + "; pick a folder you can write to",
                    e);
        }
    }
}
