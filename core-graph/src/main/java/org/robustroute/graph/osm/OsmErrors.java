package org.robustroute.graph.osm;

import java.io.EOFException;
import java.nio.file.Path;
import java.util.zip.ZipException;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Progress;
import org.xml.sax.SAXParseException;

/**
 * Turns what osmosis throws while reading a file into a {@link DataException} that names the file, what is wrong
 * and what to do. Cancellation and our own {@link DataException}s pass through unchanged.
 */
final class OsmErrors {
    private static final String AGAIN = "the file is damaged or incomplete; download or export it again";

    private OsmErrors() {
    }

    static RuntimeException translate(Throwable e, Path file, OsmFormat format) {
        for (Throwable t = e; t != null; t = t.getCause()) {
            if (t instanceof Progress.CancelledException) {
                return (Progress.CancelledException) t;
            }
            if (t instanceof DataException) {
                return (DataException) t;
            }
        }
        for (Throwable t = e; t != null; t = t.getCause()) {
            if (t instanceof SAXParseException) {
                SAXParseException s = (SAXParseException) t;
                return new DataException("OSM file " + file + " is not well-formed " + format.description()
                        + ": line " + s.getLineNumber() + ", column " + s.getColumnNumber() + ": " + s.getMessage()
                        + "; " + AGAIN + ".", e);
            }
        }
        for (Throwable t = e; t != null; t = t.getCause()) {
            if (t instanceof EOFException || t instanceof ZipException
                    || (t.getMessage() != null && t.getMessage().contains("end of ZLIB input"))) {
                return new DataException("OSM file " + file + " ends too early or is corrupt (" + format.description()
                        + ": " + message(t) + "); " + AGAIN + ".", e);
            }
        }
        if (e instanceof OutOfMemoryError) {
            return new DataException("OSM file " + file + " needs more memory than the Java heap allows; run with"
                    + " a larger -Xmx or import a smaller extract.", e);
        }
        return new DataException("cannot read OSM file " + file + " as " + format.description() + ": "
                + describeChain(e) + "; " + AGAIN + ".", e);
    }

    private static String message(Throwable t) {
        return t.getMessage() == null ? t.getClass().getSimpleName() : t.getMessage();
    }

    private static String describeChain(Throwable e) {
        StringBuilder sb = new StringBuilder();
        for (Throwable t = e; t != null; t = t.getCause()) {
            String m = message(t);
            if (sb.indexOf(m) < 0) {
                sb.append(sb.length() == 0 ? "" : ": ").append(m);
            }
            if (t.getCause() == t) {
                break;
            }
        }
        return sb.toString();
    }
}
