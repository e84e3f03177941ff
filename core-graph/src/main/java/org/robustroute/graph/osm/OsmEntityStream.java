package org.robustroute.graph.osm;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Collections;
import java.util.Map;
import java.util.function.Consumer;
import java.util.function.LongPredicate;
import java.util.function.Predicate;
import java.util.zip.GZIPInputStream;
import javax.xml.parsers.SAXParser;
import org.openstreetmap.osmosis.core.container.v0_6.EntityContainer;
import org.openstreetmap.osmosis.core.domain.v0_6.Entity;
import org.openstreetmap.osmosis.core.domain.v0_6.Node;
import org.openstreetmap.osmosis.core.domain.v0_6.Way;
import org.openstreetmap.osmosis.core.task.v0_6.Sink;
import org.openstreetmap.osmosis.xml.common.CompressionActivator;
import org.openstreetmap.osmosis.xml.common.CompressionMethod;
import org.openstreetmap.osmosis.xml.common.SaxParserFactory;
import org.openstreetmap.osmosis.xml.v0_6.impl.OsmHandler;
import org.robustroute.graph.InputLimits;
import org.robustroute.graph.Progress;
import org.xml.sax.Locator;
import org.xml.sax.SAXException;

/**
 * One pass over the entities of an OSM file with osmosis (its PBF decoder on a small thread pool,
 * {@link PbfBlockStream}, or its XML handler on a parser of ours that keeps the line and column for error
 * messages), with progress and cancellation.
 */
final class OsmEntityStream {
    /** Check for cancellation and report progress every this many OSM entities. */
    private static final int PROGRESS_EVERY = 1 << 14;

    private final Path file;
    private final OsmFormat format;
    private final Progress progress;

    /** The PBF reader, kept from pass to pass: the node pass reads only the blocks the ways pass found nodes in. */
    private final PbfBlockStream pbf;

    /**
     * @param blockStarts of a PBF file, the byte offset of each block ({@link PbfStructure#check}); else null
     */
    OsmEntityStream(Path file, OsmFormat format, long[] blockStarts, Progress progress) {
        this.file = file;
        this.format = format;
        this.progress = progress;
        this.pbf = format == OsmFormat.PBF ? new PbfBlockStream(file, blockStarts) : null;
    }

    /** OSM nodes and ways in the file, counted by the last pass (whether handed over or not). */
    private long nodes;
    private long ways;

    /**
     * One pass over the file. The consumer gets at least the entities of {@code part} (of a PBF file exactly those:
     * the others are not even built), and of the nodes at least those {@code wantedNode} accepts.
     *
     * @param part       what the pass needs
     * @param wantedNode in the node pass, the ids of the nodes needed (null: all)
     * @param wantedWay  in the ways pass, the values of the first {@code highway} tag (null: none) of the ways
     *                   needed (null: all)
     * @return the number of entities (nodes, ways, relations, bounds) in the file
     */
    long run(String stage, Consumer<Entity> consumer, long expected, PbfBlockStream.Part part,
             LongPredicate wantedNode, Predicate<String> wantedWay) {
        progress.update(stage, 0, expected);
        EntitySink sink = new EntitySink(stage, consumer, expected);
        if (format == OsmFormat.PBF) {
            try {
                PbfBlockStream.Counts c = pbf.run(part, wantedNode, wantedWay, sink, progress);
                nodes = c.nodes;
                ways = c.ways;
                return c.entities;
            } catch (PbfBlockStream.BlockFailure e) {
                throw OsmErrors.translate(e.getCause(), file, format, "PBF block " + e.block + " at byte " + e.start);
            } catch (RuntimeException | Error e) {
                throw OsmErrors.translate(e, file, format, (String) null);
            }
        }
        // osmosis' XmlReader answers any XML syntax error by retrying the file as gzip, which hides the line and
        // column of the error; so the XML is parsed here with osmosis' own handler.
        LocatedHandler handler = new LocatedHandler(sink, file);
        FailureRecorder recorder = null;
        try (InputStream raw = new BufferedInputStream(Files.newInputStream(file), 1 << 16)) {
            recorder = new FailureRecorder(decompress(raw));
            sink.initialize(Collections.emptyMap());
            SAXParser parser = SaxParserFactory.createParser();
            // an OSM file needs no external entities or DTD: resolving them would let a file make this program
            // fetch URLs or read local files (XXE); a DOCTYPE naming one is ignored, its entities are refused
            org.xml.sax.XMLReader xml = parser.getXMLReader();
            xml.setFeature("http://xml.org/sax/features/external-general-entities", false);
            xml.setFeature("http://xml.org/sax/features/external-parameter-entities", false);
            xml.setFeature("http://apache.org/xml/features/nonvalidating/load-external-dtd", false);
            parser.parse(new BufferedInputStream(recorder, 1 << 16), handler);
            sink.complete();
            nodes = sink.nodes;
            ways = sink.ways;
        } catch (IOException | SAXException | RuntimeException | Error e) {
            // the XML parser reports a read failure of the stream (gzip cut short) as "premature end of file"
            Throwable cause = recorder != null && recorder.failure != null ? recorder.failure : e;
            throw OsmErrors.translate(cause, file, format, handler.locator);
        } finally {
            sink.close();
        }
        return sink.seen;
    }

    /** @return the OSM nodes in the file, as the last pass counted them */
    long nodes() {
        return nodes;
    }

    /** @return the OSM ways in the file, as the last pass counted them */
    long ways() {
        return ways;
    }

    /**
     * Gzip goes through the JDK's stream, which reports a file cut short (osmosis' stream ends quietly there);
     * bzip2 through osmosis' (commons-compress).
     */
    private InputStream decompress(InputStream raw) throws IOException {
        switch (format) {
            case XML_GZIP:
                return new GZIPInputStream(raw, 1 << 16);
            case XML_BZIP2:
                return new CompressionActivator(CompressionMethod.BZip2).createCompressionInputStream(raw);
            default:
                return raw;
        }
    }

    /** Osmosis' XML handler that remembers where the parser is, for error messages. */
    private static final class LocatedHandler extends OsmHandler {
        Locator locator;
        private final Path file;
        /** Node references of the way being parsed; osmosis holds them all until the way ends. */
        private long wayNodes;

        LocatedHandler(Sink sink, Path file) {
            super(sink, false);
            this.file = file;
        }

        @Override
        public void setDocumentLocator(Locator l) {
            super.setDocumentLocator(l);
            this.locator = l;
        }

        @Override
        public void startElement(String uri, String localName, String qName, org.xml.sax.Attributes attributes) {
            if ("way".equals(qName)) {
                wayNodes = 0;
            } else if ("nd".equals(qName) && ++wayNodes > InputLimits.OSM_WAY_NODES.value()) {
                throw InputLimits.OSM_WAY_NODES.exceeded("OSM file " + file + ": the way at line "
                        + (locator == null ? "?" : locator.getLineNumber()) + " has too many nodes");
            }
            super.startElement(uri, localName, qName, attributes);
        }
    }

    private final class EntitySink implements PbfBlockStream.CountingSink {
        private final String stage;
        private final Consumer<Entity> consumer;
        private final long expected;
        private long seen;
        private long nodes;
        private long ways;

        EntitySink(String stage, Consumer<Entity> consumer, long expected) {
            this.stage = stage;
            this.consumer = consumer;
            this.expected = expected;
        }

        @Override
        public void process(EntityContainer container) {
            if (++seen % PROGRESS_EVERY == 0) {
                progress.checkCancelled();
                progress.update(stage, seen, expected);
            }
            Entity e = container.getEntity();
            if (e instanceof Node) {
                nodes++;
            } else if (e instanceof Way) {
                ways++;
            }
            consumer.accept(e);
        }

        @Override
        public void skipped(long entities) {
            long before = seen;
            seen += entities;
            if (before / PROGRESS_EVERY != seen / PROGRESS_EVERY) {
                progress.checkCancelled();
                progress.update(stage, seen, expected);
            }
        }

        @Override
        public void initialize(Map<String, Object> metaData) {
        }

        @Override
        public void complete() {
            progress.update(stage, seen, seen);
        }

        @Override
        public void close() {
        }
    }
}
