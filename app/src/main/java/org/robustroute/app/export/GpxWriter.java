package org.robustroute.app.export;

import java.io.OutputStream;
import java.util.List;
import java.util.Locale;
import javax.xml.stream.XMLOutputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamWriter;
import org.robustroute.graph.util.AtomicFiles;

/**
 * Writes routes as GPX 1.1 tracks for navigation devices: one {@code trk} per route with its label as name and
 * time and length in the description, one {@code trkseg} of {@code trkpt} (WGS84 degrees, 7 decimals, about 1 cm)
 * with {@code ele} (metres, interpolated between the route's graph nodes) where the elevation is known. Text is
 * escaped and characters XML cannot hold are dropped. Written to a temporary file and moved into place.
 */
public final class GpxWriter {
    private static final String NS = "http://www.topografix.com/GPX/1/1";
    private static final String XSI = "http://www.w3.org/2001/XMLSchema-instance";

    private GpxWriter() {
    }

    /**
     * @param name the file's metadata name, for example the graph or scenario; may be null
     */
    public static void write(List<ExportRoute> routes, String name, java.nio.file.Path out) {
        AtomicFiles.write(out, "GPX file", stream -> {
            try {
                writeXml(routes, name, stream);
            } catch (XMLStreamException e) {
                throw new java.io.IOException("XML output failed: " + e.getMessage(), e);
            }
        });
    }

    private static void writeXml(List<ExportRoute> routes, String name, OutputStream stream)
            throws XMLStreamException {
        XMLStreamWriter x = XMLOutputFactory.newFactory().createXMLStreamWriter(stream, "UTF-8");
        x.writeStartDocument("UTF-8", "1.0");
        x.writeCharacters("\n");
        x.writeStartElement("gpx");
        x.writeDefaultNamespace(NS);
        x.writeNamespace("xsi", XSI);
        x.writeAttribute("version", "1.1");
        x.writeAttribute("creator", "RobustRoute");
        x.writeAttribute(XSI, "schemaLocation", NS + " http://www.topografix.com/GPX/1/1/gpx.xsd");
        if (name != null) {
            x.writeCharacters("\n  ");
            x.writeStartElement("metadata");
            element(x, "name", name);
            x.writeEndElement();
        }
        for (ExportRoute r : routes) {
            x.writeCharacters("\n  ");
            x.writeStartElement("trk");
            if (r.label() != null) {
                element(x, "name", r.label());
            }
            element(x, "desc", String.format(Locale.ROOT, "%.1f min, %.2f km", r.path().timeS() / 60,
                    r.path().lengthM() / 1000));
            x.writeStartElement("trkseg");
            RoutePoints pts = RoutePoints.of(r.path());
            for (int i = 0; i < pts.lat.length; i++) {
                x.writeCharacters("\n    ");
                x.writeStartElement("trkpt");
                x.writeAttribute("lat", String.format(Locale.ROOT, "%.7f", pts.lat[i]));
                x.writeAttribute("lon", String.format(Locale.ROOT, "%.7f", pts.lon[i]));
                if (!Double.isNaN(pts.ele[i])) {
                    element(x, "ele", String.format(Locale.ROOT, "%.2f", pts.ele[i]));
                }
                x.writeEndElement();
            }
            x.writeEndElement();
            x.writeEndElement();
        }
        x.writeCharacters("\n");
        x.writeEndElement();
        x.writeCharacters("\n");
        x.writeEndDocument();
        x.flush();
        x.close();
    }

    private static void element(XMLStreamWriter x, String tag, String text) throws XMLStreamException {
        x.writeStartElement(tag);
        x.writeCharacters(xmlSafe(text));
        x.writeEndElement();
    }

    /** @return the text without the characters XML 1.0 cannot hold (most control characters, lone surrogates) */
    static String xmlSafe(String s) {
        StringBuilder b = new StringBuilder(s.length());
        for (int i = 0; i < s.length(); ) {
            int c = s.codePointAt(i);
            boolean ok = c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF)
                    || (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
            if (ok) {
                b.appendCodePoint(c);
            }
            i += Character.charCount(c);
        }
        return b.toString();
    }
}
