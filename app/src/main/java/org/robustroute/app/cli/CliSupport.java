package org.robustroute.app.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphFile;

/** Small pieces shared by the commands: coordinates, graph loading, formatting. */
public final class CliSupport {
    private CliSupport() {
    }

    /**
     * Parses {@code LAT,LON} in degrees.
     *
     * @param option the option name for the message, for example {@code --from}
     */
    public static double[] parseLatLon(String option, String text) {
        String[] p = text.split(",");
        if (p.length != 2) {
            throw new DataException(option + " '" + text + "' must be LAT,LON in degrees, for example 50.03,11.56");
        }
        try {
            double lat = Double.parseDouble(p[0].trim());
            double lon = Double.parseDouble(p[1].trim());
            if (!Double.isFinite(lat) || !Double.isFinite(lon)) {
                throw new DataException(option + " '" + text + "': latitude and longitude must be numbers in"
                        + " degrees, for example 50.03,11.56");
            }
            if (lat < -90 || lat > 90 || lon < -180 || lon > 180) {
                throw new DataException(option + " '" + text + "': latitude must be in -90..90 and longitude in "
                        + "-180..180 (is the order LAT,LON?)");
            }
            return new double[]{lat, lon};
        } catch (NumberFormatException e) {
            throw new DataException(option + " '" + text + "' must be LAT,LON in degrees, for example 50.03,11.56");
        }
    }

    /** Reads a graph file, with a clear message when it does not exist or is a directory. */
    public static Graph loadGraph(Path file) {
        if (Files.isDirectory(file)) {
            throw new DataException("graph file " + file + " is a directory; give the graph file (.rrg) itself,"
                    + " as written by 'robustroute import' or 'robustroute preprocess'");
        }
        if (!Files.exists(file)) {
            throw new DataException("graph file " + file + " does not exist; build one with 'robustroute import' "
                    + "or 'robustroute preprocess'");
        }
        return GraphFile.read(file);
    }

    /** @return a duration as {@code 1 h 02 min}, {@code 12 min 05 s} or {@code 42 s} */
    public static String formatDuration(double seconds) {
        if (Double.isInfinite(seconds)) {
            return "unreachable";
        }
        long s = Math.round(seconds);
        if (s >= 3600) {
            return String.format(Locale.ROOT, "%d h %02d min", s / 3600, (s % 3600) / 60);
        }
        if (s >= 60) {
            return String.format(Locale.ROOT, "%d min %02d s", s / 60, s % 60);
        }
        return s + " s";
    }

    /** @return a length as {@code 12.34 km} or {@code 850 m} */
    public static String formatLength(double metres) {
        return metres >= 1000 ? String.format(Locale.ROOT, "%.2f km", metres / 1000)
                : String.format(Locale.ROOT, "%.0f m", metres);
    }
}
