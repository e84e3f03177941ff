package org.robustroute.graph.osm;

import java.io.EOFException;
import java.nio.file.Path;
import java.util.zip.ZipException;
import org.openstreetmap.osmosis.core.OsmosisRuntimeException;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Progress;
import org.xml.sax.Locator;
import org.xml.sax.SAXParseException;

/**
 * Turns what osmosis throws while reading a file into a {@link DataException} that names the file, what is wrong
 * and what to do. Cancellation and our own {@link DataException}s pass through unchanged.
 */
final class OsmErrors {
    private static final String AGAIN = "the file is damaged or incomplete; download or export it again";

    private OsmErrors() {
    }

    /**
     * @param locator where the XML parser was when it failed, or null
     */
    static RuntimeException translate(Throwable e, Path file, OsmFormat format, Locator locator) {
        return translate(e, file, format, locator == null ? null : "near line " + locator.getLineNumber()
                + ", column " + locator.getColumnNumber());
    }

    /**
     * @param where where in the file the reader was when it failed ("PBF block 3 at byte 123456"), or null
     */
    static RuntimeException translate(Throwable e, Path file, OsmFormat format, String where) {
        for (Throwable t = e; t != null; t = t.getCause()) {
            if (t instanceof Progress.CancelledException) {
                return (Progress.CancelledException) t;
            }
            if (t instanceof DataException) {
                return (DataException) t;
            }
        }
        for (Throwable t = e; t != null; t = t.getCause()) {
            if (t instanceof RuntimeException && !(t instanceof java.io.UncheckedIOException)
                    && !(t instanceof OsmosisRuntimeException) && thrownIn(t, "crosby.binary.")) {
                // the PBF decoder indexes its tables with what the file says; damage shows as an index or size
                // error there, which is the file's fault, not a bug here: no cause, so the message is the refusal
                return new DataException("OSM file " + file + " is a damaged PBF file: "
                        + (where == null ? "a data block" : where) + " does not decode ("
                        + t.getClass().getSimpleName() + ": " + message(t) + "); " + AGAIN + ".");
            }
        }
        for (Throwable t = e; t != null; t = t.getCause()) {
            if (t instanceof SAXParseException) {
                SAXParseException s = (SAXParseException) t;
                return new DataException("OSM file " + file + " is not well-formed " + format.description()
                        + ": line " + s.getLineNumber() + ", column " + s.getColumnNumber() + ": "
                        + clean(s.getMessage()) + "; " + AGAIN + ".", e);
            }
        }
        for (Throwable t = e; t != null; t = t.getCause()) {
            if (t instanceof EOFException || t instanceof ZipException
                    || (t.getMessage() != null && t.getMessage().contains("end of ZLIB input"))) {
                return new DataException("OSM file " + file + " ends too early or is corrupt (" + format.description()
                        + (where != null && format == OsmFormat.PBF ? ", " + where : "") + ": " + message(t) + "); "
                        + AGAIN + ".", e);
            }
        }
        String chain = describeChain(e);
        String at = where == null ? "" : " (" + where + ")";
        if (chain.contains("does not appear to be an OSM XML file")) {
            return new DataException("OSM file " + file + " is XML but not OSM XML (its root element is not <osm>);"
                    + " give an OpenStreetMap extract as .osm, .osm.gz, .osm.bz2 or .pbf.", e);
        }
        if (chain.contains("does not have a version attribute")) {
            return new DataException("OSM file " + file + " is not valid OSM 0.6 XML" + at + ": " + chain
                    + ". Every node, way and relation needs a version attribute (files saved by editors with new,"
                    + " unuploaded objects lack it); add version=\"1\" or export the area from OpenStreetMap.", e);
        }
        if (e instanceof OutOfMemoryError) {
            return new DataException("OSM file " + file + " needs more memory than the Java heap allows; run with"
                    + " a larger -Xmx or import a smaller extract.", e);
        }
        return new DataException("cannot read OSM file " + file + " as " + format.description() + at + ": "
                + chain + "; " + AGAIN + ".", e);
    }

    /** @return true when the throwable was raised in a class of that package */
    private static boolean thrownIn(Throwable t, String packagePrefix) {
        StackTraceElement[] st = t.getStackTrace();
        return st.length > 0 && st[0].getClassName().startsWith(packagePrefix);
    }

    private static String message(Throwable t) {
        return t.getMessage() == null ? t.getClass().getSimpleName() : clean(t.getMessage());
    }

    /** Drops the full stop and blanks at the end, so that messages can be joined. */
    private static String clean(String m) {
        // the parser quotes the file, which may hold line breaks: a refusal is one line
        String s = m == null ? "" : m.replaceAll("\\s+", " ").trim();
        while (s.endsWith(".")) {
            s = s.substring(0, s.length() - 1).trim();
        }
        return s;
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
