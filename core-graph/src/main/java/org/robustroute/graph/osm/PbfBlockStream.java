package org.robustroute.graph.osm;

import crosby.binary.Osmformat;
import crosby.binary.file.BlockInputStream;
import crosby.binary.file.FileBlock;
import crosby.binary.osmosis.OsmosisBinaryParser;
import java.io.ByteArrayInputStream;
import java.io.EOFException;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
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
import java.util.function.Predicate;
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
 * One pass over a PBF file that decodes its blocks with osmosis' decoder (its frame reader, which inflates the
 * blob, and {@link OsmosisBinaryParser}) on a small thread pool and hands the entities to a consumer on the calling
 * thread in file order. The calling thread only reads the blocks' bytes and hands the entities over.
 * <p>
 * A pass asks for a {@link Part} of the file: the entities of the other part are counted but not built (osmosis
 * builds a full entity, with its tags, user and timestamp, for every node). The ways pass may name the ways it
 * wants by their {@code highway} tag (the others are counted, not built), and counts the blocks that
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
     * @param blockStarts the byte offset of each block's frame ({@link PbfStructure#check}, which has checked that
     *                    the frames are whole)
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
        /** OSM ways in the file, built or not */
        long ways;
    }

    /**
     * @param part       which entities to build and hand over
     * @param wantedNode in the node pass, the ids of the nodes to build (null: all)
     * @param wantedWay  in the ways pass, the values of the first {@code highway} tag (null when untagged) of the
     *                   ways to build (null: all)
     * @param sink       receives the entities on the calling thread, in file order
     * @param progress   checked for cancellation after each block
     * @return what the pass saw
     * @throws BlockFailure when a block cannot be read or decoded, with its index and byte offset
     */
    Counts run(Part part, LongPredicate wantedNode, Predicate<String> wantedWay, CountingSink sink,
               Progress progress) {
        int threads = Math.max(1, Math.min(MAX_THREADS, Runtime.getRuntime().availableProcessors()));
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "osm-pbf-decode");
            t.setDaemon(true);
            return t;
        });
        Counts counts = new Counts();
        ArrayDeque<Pending> pending = new ArrayDeque<>();
        boolean learn = part == Part.WAYS_AND_RELATIONS && !blocksKnown;
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
            sink.initialize(Map.of());
            long size = ch.size();
            for (int i = 0; i < blockStarts.length; i++) {
                if (part == Part.NODES && blocksKnown && withoutNodes.get(i)) {
                    // the ways pass decoded it and found no nodes: not even read
                    counts.entities += blockEntities.get(i);
                    sink.skipped(blockEntities.get(i));
                    continue;
                }
                long start = blockStarts[i];
                long end = i + 1 < blockStarts.length ? blockStarts[i + 1] : size;
                byte[] frame;
                try {
                    frame = read(ch, start, end - start);
                } catch (IOException e) {
                    drain(pending, part, learn, sink, counts, progress);
                    throw new BlockFailure(i, start, new OsmosisRuntimeException("Unable to process PBF stream", e));
                }
                pending.add(new Pending(i, start, pool.submit(() -> decode(frame, part, wantedNode, wantedWay))));
                while (pending.size() > 2 * threads) {
                    deliver(pending.poll(), part, learn, sink, counts, progress);
                }
            }
            drain(pending, part, learn, sink, counts, progress);
            sink.complete();
            blocksKnown |= learn;
            return counts;
        } catch (IOException e) {
            throw new BlockFailure(0, 0, new OsmosisRuntimeException("Unable to process PBF stream", e));
        } finally {
            for (Pending p : pending) {
                p.result.cancel(true);
            }
            pool.shutdownNow();
        }
    }

    /** @return the {@code length} bytes at {@code start} */
    private static byte[] read(FileChannel ch, long start, long length) throws IOException {
        if (length > Integer.MAX_VALUE - 8) {
            throw new IOException("a block of " + length + " bytes");
        }
        ByteBuffer b = ByteBuffer.allocate((int) length);
        while (b.hasRemaining()) {
            if (ch.read(b, start + b.position()) < 0) {
                throw new EOFException("the file ends inside the block (it changed while it was read?)");
            }
        }
        return b.array();
    }

    private void drain(ArrayDeque<Pending> pending, Part part, boolean learn, CountingSink sink, Counts counts,
                       Progress progress) {
        while (!pending.isEmpty()) {
            deliver(pending.poll(), part, learn, sink, counts, progress);
        }
    }

    /** Hands one decoded block to the sink, on the calling thread. */
    private void deliver(Pending p, Part part, boolean learn, CountingSink sink, Counts counts, Progress progress) {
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
        counts.ways += d.ways;
        sink.skipped(d.skipped);
        if (learn) {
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

    /**
     * Runs on a pool thread: osmosis' frame reader reads the block's header, inflates its blob and hands it to the
     * parser, as it does in a sequential read.
     */
    private static Decoded decode(byte[] frame, Part part, LongPredicate wantedNode, Predicate<String> wantedWay)
            throws IOException {
        PartParser parser = new PartParser(part, wantedNode, wantedWay);
        new BlockInputStream(new ByteArrayInputStream(frame), parser).process();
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
        long ways;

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
        private final Predicate<String> wantedWay;

        PartParser(Part part, LongPredicate wantedNode, Predicate<String> wantedWay) {
            this.part = part;
            this.wantedNode = wantedNode;
            this.wantedWay = wantedWay;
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
            out.ways += ways.size();
            if (part != Part.WAYS_AND_RELATIONS) {
                out.skipped += ways.size();
            } else if (wantedWay == null) {
                super.parseWays(ways);
            } else {
                List<Osmformat.Way> wanted = new ArrayList<>();
                for (Osmformat.Way w : ways) {
                    if (wantedWay.test(highway(w))) {
                        wanted.add(w);
                    } else {
                        out.skipped++;
                    }
                }
                super.parseWays(wanted);
            }
        }

        /**
         * @return the value of the way's first {@code highway} tag, or null; looks up every string of the way that
         *     osmosis would (its tags and user), so that a damaged index is refused as osmosis refuses it
         */
        private String highway(Osmformat.Way w) {
            String highway = null;
            for (int i = 0; i < w.getKeysCount(); i++) {
                String key = getStringById(w.getKeys(i));
                String value = getStringById(w.getVals(i));
                if (highway == null && "highway".equals(key)) {
                    highway = value;
                }
            }
            if (w.hasInfo() && w.getInfo().getUid() >= 0) {
                getStringById(w.getInfo().getUserSid());
            }
            return highway;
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
        /** index of the block in the file */
        final int block;
        /** byte offset of the block (or of the failed read) in the file */
        final long start;

        BlockFailure(int block, long start, Throwable cause) {
            super(cause);
            this.block = block;
            this.start = start;
        }
    }
}
