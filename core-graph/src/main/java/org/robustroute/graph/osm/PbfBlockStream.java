package org.robustroute.graph.osm;

import crosby.binary.Osmformat;
import crosby.binary.file.BlockInputStream;
import crosby.binary.file.BlockReaderAdapter;
import crosby.binary.file.FileBlock;
import crosby.binary.file.FileBlockPosition;
import crosby.binary.osmosis.OsmosisBinaryParser;
import java.io.BufferedInputStream;
import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.BitSet;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.LongPredicate;
import org.openstreetmap.osmosis.core.OsmosisRuntimeException;
import org.openstreetmap.osmosis.core.container.v0_6.EntityContainer;
import org.openstreetmap.osmosis.core.container.v0_6.NodeContainer;
import org.openstreetmap.osmosis.core.domain.v0_6.CommonEntityData;
import org.openstreetmap.osmosis.core.domain.v0_6.Entity;
import org.openstreetmap.osmosis.core.domain.v0_6.Node;
import org.openstreetmap.osmosis.core.domain.v0_6.OsmUser;
import org.openstreetmap.osmosis.core.domain.v0_6.Tag;
import org.openstreetmap.osmosis.core.task.v0_6.Sink;
import org.robustroute.graph.Progress;
import org.robustroute.graph.util.LongList;

/**
 * One pass over a PBF file that decodes its blocks with osmosis' decoder ({@link OsmosisBinaryParser}) on a small
 * thread pool and hands the entities to a consumer on the calling thread in file order.
 * <p>
 * A pass asks for a {@link Part} of the file: the entities of the other part are counted but not built (osmosis
 * builds a full entity, with its tags, user and timestamp, for every node). The ways pass counts the blocks that
 * hold dense nodes alone without decoding them ({@link DenseOnly}); the node pass does not read the blocks the
 * ways pass found without nodes, and of the nodes of the others builds only those it names; the rest are decoded
 * far enough to check them (string indexes, array lengths, as osmosis would) and counted. Blocks the ways pass
 * skipped are decoded in full by the node pass, so a damaged block is refused either way.
 */
final class PbfBlockStream {
    /** What a pass needs from the file. */
    enum Part {
        /** ways and relations (and the header's bounds) */
        WAYS_AND_RELATIONS,
        /** nodes (and the header's bounds) */
        NODES
    }

    /** Osmosis' entity data for a dense node without version or changeset. */
    private static final int NOVERSION = -1;
    private static final long NOCHANGESET = -1L;
    /** Decoding threads: more than the 2 to 4 a desktop spares do not pay, each holds a decoded block. */
    private static final int MAX_THREADS = 4;

    private final Path file;
    private final long[] blockStarts;
    /** Learnt by the ways pass, for the node pass: the blocks without nodes, and each block's entity count. */
    private final BitSet withoutNodes = new BitSet();
    private final LongList blockEntities = new LongList();
    private boolean blocksKnown;

    /**
     * @param file        a PBF file
     * @param blockStarts the byte offset of each block ({@link PbfStructure#check}), for messages
     */
    PbfBlockStream(Path file, long[] blockStarts) {
        this.file = file;
        this.blockStarts = blockStarts;
    }

    /** A sink that is also told of the entities not built, so that it can count them. */
    interface CountingSink extends Sink {
        /** @param entities entities of the file passed over without being built */
        void skipped(long entities);
    }

    /** What one pass saw. */
    static final class Counts {
        /** entities in the file, built or not */
        long entities;
        /** OSM nodes in the file, built or not */
        long nodes;
    }

    /**
     * @param part       which entities to build and hand over
     * @param wantedNode in the node pass, the ids of the nodes to build (null: all)
     * @param sink       receives the entities on the calling thread, in file order
     * @param progress   checked for cancellation after each block
     * @return what the pass saw
     * @throws BlockFailure when a block cannot be read or decoded, with its index and byte offset
     */
    Counts run(Part part, LongPredicate wantedNode, CountingSink sink, Progress progress) {
        int threads = Math.max(1, Math.min(MAX_THREADS, Runtime.getRuntime().availableProcessors()));
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "osm-pbf-decode");
            t.setDaemon(true);
            return t;
        });
        Counts counts = new Counts();
        Reader reader = new Reader(part, wantedNode, sink, counts, progress, pool, 2 * threads);
        boolean learn = part == Part.WAYS_AND_RELATIONS && !blocksKnown;
        try (CountingStream in = new CountingStream(new BufferedInputStream(Files.newInputStream(file), 1 << 16))) {
            reader.in = in;
            sink.initialize(Map.of());
            try {
                new BlockInputStream(in, reader).process();
            } catch (IOException | RuntimeException | Error e) {
                if (e == reader.delivering) {
                    throw (RuntimeException) e;
                }
                // the next block could not be read or inflated (osmosis inflates as it reads, and asserts the
                // size): the blocks before it are handed over first
                reader.drain();
                int block = reader.inData ? reader.index - 1 : reader.index;
                throw new BlockFailure(block, reader.start(block), e instanceof IOException
                        ? new OsmosisRuntimeException("Unable to process PBF stream", e) : e);
            }
            reader.drain();
            sink.complete();
            blocksKnown |= learn;
            return counts;
        } catch (IOException e) {
            throw new BlockFailure(-1, 0, new OsmosisRuntimeException("Unable to process PBF stream", e));
        } finally {
            for (Pending p : reader.pending) {
                p.result.cancel(true);
            }
            pool.shutdownNow();
        }
    }

    /**
     * Takes the blocks osmosis' frame reader hands over, submits their decoding and delivers the decoded blocks in
     * order, keeping at most {@code inFlight} of them pending.
     */
    private final class Reader implements BlockReaderAdapter {
        private final OsmosisBinaryParser types = new OsmosisBinaryParser();
        private final ArrayDeque<Pending> pending = new ArrayDeque<>();
        private final Part part;
        private final LongPredicate wantedNode;
        private final CountingSink sink;
        private final Counts counts;
        private final Progress progress;
        private final ExecutorService pool;
        private final int inFlight;
        CountingStream in;
        /** index of the next block */
        int index;
        /** true from the header of a block to its hand-over: a failure then is the block's own */
        boolean inData;
        /** what the delivery of a block (the consumer, or the block's own failure) threw */
        RuntimeException delivering;

        Reader(Part part, LongPredicate wantedNode, CountingSink sink, Counts counts, Progress progress,
               ExecutorService pool, int inFlight) {
            this.part = part;
            this.wantedNode = wantedNode;
            this.sink = sink;
            this.counts = counts;
            this.progress = progress;
            this.pool = pool;
            this.inFlight = inFlight;
        }

        /** The byte offset of a block, or of the reader when the block is not known. */
        long start(int block) {
            return block < blockStarts.length ? blockStarts[block] : in.count;
        }

        @Override
        public boolean skipBlock(FileBlockPosition block) {
            int i = index++;
            inData = true;
            if (part == Part.NODES && blocksKnown && withoutNodes.get(i)) {
                // the ways pass decoded it and found no nodes: not even read
                counts.entities += blockEntities.get(i);
                sink.skipped(blockEntities.get(i));
                return true;
            }
            return types.skipBlock(block);
        }

        @Override
        public void handleBlock(FileBlock block) {
            int i = index - 1;
            inData = false;
            pending.add(new Pending(i, start(i), pool.submit(() -> decode(block, part, wantedNode))));
            try {
                while (pending.size() > inFlight) {
                    deliver(pending.poll());
                }
            } catch (RuntimeException e) {
                delivering = e;
                throw e;
            }
        }

        @Override
        public void complete() {
        }

        void drain() {
            while (!pending.isEmpty()) {
                deliver(pending.poll());
            }
        }

        private void deliver(Pending p) {
            progress.checkCancelled();
            Decoded d;
            try {
                d = p.result.get();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new Progress.CancelledException();
            } catch (CancellationException e) {
                throw new Progress.CancelledException();
            } catch (ExecutionException e) {
                throw new BlockFailure(p.index, p.start, e.getCause());
            }
            counts.entities += d.skipped;
            counts.nodes += d.nodes;
            sink.skipped(d.skipped);
            if (part == Part.WAYS_AND_RELATIONS && !blocksKnown) {
                withoutNodes.set(p.index, d.nodes == 0);
                while (blockEntities.size() <= p.index) {
                    blockEntities.add(0);
                }
                blockEntities.set(p.index, d.skipped + d.entities.size());
            }
            for (EntityContainer c : d.entities) {
                counts.entities++;
                sink.process(c);
            }
        }
    }

    /** Runs on a pool thread. */
    private static Decoded decode(FileBlock block, Part part, LongPredicate wantedNode) {
        PartParser parser = new PartParser(part, wantedNode);
        parser.handleBlock(block);
        return parser.out;
    }

    /** A block in decoding: its index and byte offset in the file, for messages. */
    private record Pending(int index, long start, Future<Decoded> result) {
    }

    /** The entities of one block that the pass wants, and how many it did not build. */
    private static final class Decoded implements Sink {
        final List<EntityContainer> entities = new ArrayList<>();
        long skipped;
        long nodes;

        @Override
        public void process(EntityContainer c) {
            if (c.getEntity() instanceof Node) {
                nodes++;
            }
            entities.add(c);
        }

        @Override
        public void initialize(Map<String, Object> metaData) {
        }

        @Override
        public void complete() {
        }

        @Override
        public void close() {
        }
    }

    /** Osmosis' parser, building only the entities of one part. */
    private static final class PartParser extends OsmosisBinaryParser {
        final Decoded out = new Decoded();
        private final Part part;
        private final LongPredicate wantedNode;

        PartParser(Part part, LongPredicate wantedNode) {
            this.part = part;
            this.wantedNode = wantedNode;
            setSink(out);
        }

        @Override
        public void handleBlock(FileBlock block) {
            if (part == Part.WAYS_AND_RELATIONS && "OSMData".equals(block.getType())) {
                long nodes = DenseOnly.nodes(block.getData());
                if (nodes >= 0) {
                    // a block of dense nodes alone, as most are: counted without decoding it
                    out.skipped += nodes;
                    out.nodes += nodes;
                    return;
                }
            }
            super.handleBlock(block);
        }

        @Override
        protected void parseNodes(List<Osmformat.Node> nodes) {
            if (part == Part.NODES) {
                super.parseNodes(nodes);
            } else {
                out.skipped += nodes.size();
                out.nodes += nodes.size();
            }
        }

        @Override
        protected void parseDense(Osmformat.DenseNodes nodes) {
            if (part != Part.NODES) {
                out.skipped += nodes.getIdCount();
                out.nodes += nodes.getIdCount();
            } else if (wantedNode == null) {
                super.parseDense(nodes);
            } else {
                parseWantedDense(nodes);
            }
        }

        @Override
        protected void parseWays(List<Osmformat.Way> ways) {
            if (part == Part.WAYS_AND_RELATIONS) {
                super.parseWays(ways);
            } else {
                out.skipped += ways.size();
            }
        }

        @Override
        protected void parseRelations(List<Osmformat.Relation> rels) {
            if (part == Part.WAYS_AND_RELATIONS) {
                super.parseRelations(rels);
            } else {
                out.skipped += rels.size();
            }
        }

        /**
         * Osmosis' {@code parseDense}, step for step (the same deltas, coordinates, string lookups and entity
         * data), but building the nodes the pass wants only.
         */
        private void parseWantedDense(Osmformat.DenseNodes nodes) {
            long lastId = 0;
            long lastLat = 0;
            long lastLon = 0;
            int j = 0;
            long lastTimestamp = 0;
            long lastChangeset = 0;
            int lastUserSid = 0;
            int lastUid = 0;
            Osmformat.DenseInfo di = nodes.hasDenseinfo() ? nodes.getDenseinfo() : null;
            int count = nodes.getIdCount();
            boolean hasTags = nodes.getKeysValsCount() > 0;
            for (int i = 0; i < count; i++) {
                long lat = nodes.getLat(i) + lastLat;
                lastLat = lat;
                long lon = nodes.getLon(i) + lastLon;
                lastLon = lon;
                long id = nodes.getId(i) + lastId;
                lastId = id;
                boolean wanted = wantedNode.test(id);
                List<Tag> tags = wanted ? new ArrayList<>(0) : null;
                if (hasTags) {
                    while (nodes.getKeysVals(j) != 0) {
                        String key = getStringById(nodes.getKeysVals(j++));
                        String value = getStringById(nodes.getKeysVals(j++));
                        if (wanted) {
                            tags.add(new Tag(key, value));
                        }
                    }
                    j++;
                }
                out.nodes++;
                if (di != null) {
                    int uid = di.getUid(i) + lastUid;
                    lastUid = uid;
                    int userSid = di.getUserSid(i) + lastUserSid;
                    lastUserSid = userSid;
                    long timestamp = di.getTimestamp(i) + lastTimestamp;
                    lastTimestamp = timestamp;
                    int version = di.getVersion(i);
                    long changeset = di.getChangeset(i) + lastChangeset;
                    lastChangeset = changeset;
                    String userName = uid < 0 ? null : getStringById(userSid);
                    if (wanted) {
                        OsmUser user = uid < 0 ? OsmUser.NONE : new OsmUser(uid, userName);
                        java.util.Date date = new java.util.Date(date_granularity * timestamp);
                        emit(new Node(new CommonEntityData(id, version, date, user, changeset, tags), parseLat(lat),
                                parseLon(lon)));
                    } else {
                        out.skipped++;
                    }
                } else if (wanted) {
                    emit(new Node(new CommonEntityData(id, NOVERSION, NODATE, OsmUser.NONE, NOCHANGESET, tags),
                            parseLat(lat), parseLon(lon)));
                } else {
                    out.skipped++;
                }
            }
        }

        private void emit(Node n) {
            out.entities.add(new NodeContainer(n));
        }
    }

    /** A block that could not be read or decoded. */
    static final class BlockFailure extends RuntimeException {
        private static final long serialVersionUID = 1L;
        /** index of the block in the file, -1 when its frame could not be read */
        final int block;
        /** byte offset of the block (or of the failed read) in the file */
        final long start;

        BlockFailure(int block, long start, Throwable cause) {
            super(cause);
            this.block = block;
            this.start = start;
        }
    }

    /** Counts the bytes read, so that a block's offset is known. */
    private static final class CountingStream extends FilterInputStream {
        long count;

        CountingStream(InputStream in) {
            super(in);
        }

        @Override
        public int read() throws IOException {
            int b = super.read();
            if (b >= 0) {
                count++;
            }
            return b;
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            int n = super.read(b, off, len);
            if (n > 0) {
                count += n;
            }
            return n;
        }

        /**
         * Skips all {@code n} bytes but at the end of the file: osmosis' frame reader skips a block with one call and
         * does not look at how much was skipped, and a buffered stream skips no further than its buffer.
         */
        @Override
        public long skip(long n) throws IOException {
            long done = 0;
            while (done < n) {
                long s = super.skip(n - done);
                if (s <= 0) {
                    if (super.read() < 0) {
                        break;
                    }
                    s = 1;
                }
                done += s;
            }
            count += done;
            return done;
        }
    }
}
