package org.robustroute.graph.osm;

import java.nio.file.Path;
import java.util.Locale;
import org.openstreetmap.osmosis.core.OsmosisConstants;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.StronglyConnectedComponents;
import org.robustroute.graph.rules.AccessConfig;
import org.robustroute.graph.rules.RoadRules;
import org.robustroute.graph.rules.TurnExpansion;
import org.robustroute.graph.util.Checksums;

/**
 * Imports the road graph of an OSM file: reads the roads ({@link OsmRoadReader}), builds the graph, and keeps its
 * largest strongly connected component, so every node can reach every other. Either a whole graph comes back or
 * an exception: never a partial graph.
 */
public final class OsmImporter {
    /** Version of the reading rules, recorded in the graph metadata; raise it when the import changes. */
    public static final String READER_VERSION = "3";

    private OsmImporter() {
    }

    /**
     * Imports with the given speeds and the surface mapping of {@link ConfigSource#defaults()}.
     *
     * @param osm      a {@code .osm}, {@code .osm.gz}, {@code .osm.bz2} or {@code .pbf} file
     * @param speeds   drivable classes and implicit maxspeed codes ({@link RoadConfig#load()})
     * @param progress receives the stages "reading OSM ways", "reading OSM nodes", "building edges",
     *                 "building graph", "connectivity"; may cancel
     * @return the graph and a report
     * @throws DataException when the file cannot be read as OSM, naming the file and what to do
     * @throws Progress.CancelledException when cancelled
     */
    public static ImportResult importFile(Path osm, RoadSpeeds speeds, Progress progress) {
        return importFile(osm, speeds, RoadConfig.loadSurfaces(ConfigSource.defaults()), progress);
    }

    /**
     * Imports with the speeds and surface mapping of one config source.
     *
     * @param osm      the OSM file
     * @param config   where {@code roads.yaml} comes from
     * @param progress receives the stages; may cancel
     * @return the graph and a report
     */
    public static ImportResult importFile(Path osm, ConfigSource config, Progress progress) {
        return importFile(osm, RoadConfig.load(config), RoadConfig.loadSurfaces(config), AccessConfig.load(config),
                progress);
    }

    /**
     * @param osm      the OSM file
     * @param speeds   drivable classes and implicit maxspeed codes
     * @param surfaces friction category of OSM surface values ({@link RoadConfig#loadSurfaces})
     * @param progress receives the stages; may cancel
     * @return the graph and a report
     */
    public static ImportResult importFile(Path osm, RoadSpeeds speeds, SurfaceRules surfaces, Progress progress) {
        return importFile(osm, speeds, surfaces, AccessConfig.load(), progress);
    }

    /**
     * @param osm      the OSM file
     * @param speeds   drivable classes and implicit maxspeed codes
     * @param surfaces friction category of OSM surface values ({@link RoadConfig#loadSurfaces})
     * @param access   which access tags, limits and barriers are read ({@code config/access.yaml})
     * @param progress receives the stages; may cancel
     * @return the graph (with the junctions that turn restrictions and barriers pass split) and a report
     */
    public static ImportResult importFile(Path osm, RoadSpeeds speeds, SurfaceRules surfaces, AccessConfig access,
                                          Progress progress) {
        long t0 = System.nanoTime();
        ImportWarnings warnings = new ImportWarnings();
        OsmRoadReader reader = new OsmRoadReader(speeds, surfaces, access, warnings, progress);
        GraphBuilder all = reader.read(osm);
        progress.checkCancelled();
        progress.update("building graph", 0, 1);
        Graph full = all.build();
        progress.update("building graph", 1, 1);
        progress.checkCancelled();
        progress.update("connectivity", 0, 1);
        StronglyConnectedComponents scc = StronglyConnectedComponents.of(full);
        boolean[] mask = scc.largestMask();
        GraphBuilder kept = GraphBuilder.from(full, mask);
        progress.update("connectivity", 1, 1);
        progress.checkCancelled();
        String sha = Checksums.sha256(osm, "OSM file");
        double seconds = (System.nanoTime() - t0) / 1e9;
        kept.putMetadata("source.osm", osm.getFileName().toString());
        kept.putMetadata("source.osm.sha256", sha);
        kept.putMetadata("import.seconds", String.format(Locale.ROOT, "%.3f", seconds));
        kept.putMetadata("reader", "robustroute-osm " + READER_VERSION + ", osmosis " + OsmosisConstants.VERSION
                + ", " + reader.format().description());
        kept.putMetadata("import.ways.read", Long.toString(reader.waysRead()));
        kept.putMetadata("import.ways.kept", Long.toString(reader.roadWaysKept()));
        // turn bans need the edge ids of the connected graph; the expansion then adds the junction copies
        Graph connected = kept.build();
        RoadRules.Builder table = new RoadRules.Builder(connected.rules());
        RestrictionResolver resolver = resolve(connected, reader, mask, table, access, warnings);
        RuleCounts counts = reader.ruleCounts();
        kept.putMetadata("import.warnings", Long.toString(warnings.count()));
        counts.metadata().forEach(kept::putMetadata);
        kept.putMetadata(RuleCounts.PREFIX + "turn_bans", Integer.toString(resolver.bans().size()));
        Graph graph = TurnExpansion.apply(kept.build(), resolver.bans(), table);
        ImportReport report = new ImportReport(osm.getFileName().toString(), reader.format(), reader.waysRead(),
                reader.roadWaysKept(), graph.liveNodeCount(), graph.liveEdgeCount(),
                full.liveNodeCount() - connected.liveNodeCount(), full.liveEdgeCount() - connected.liveEdgeCount(),
                warnings.count(), warnings.first(), (System.nanoTime() - t0) / 1e9, RuleCounts.lines(graph.metadata()));
        return new ImportResult(graph, report);
    }

    private static RestrictionResolver resolve(Graph connected, OsmRoadReader reader, boolean[] mask,
                                               RoadRules.Builder table, AccessConfig access,
                                               ImportWarnings warnings) {
        int[] newId = new int[mask.length];
        int next = 0;
        for (int i = 0; i < mask.length; i++) {
            newId[i] = mask[i] ? next++ : -1;
        }
        RestrictionResolver resolver = new RestrictionResolver(connected, table, access, reader.ruleCounts(),
                warnings);
        for (RestrictionRelation r : reader.restrictions()) {
            int b = r.viaNode() != 0 ? reader.builderNode(r.viaNode()) : -1;
            resolver.restriction(r, b >= 0 ? newId[b] : -1);
        }
        reader.barrierNodes().forEach((node, items) -> {
            if (newId[node] >= 0) {
                resolver.barrier(newId[node], items);
            }
        });
        return resolver;
    }
}
