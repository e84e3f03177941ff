package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.robustroute.graph.Progress;

/**
 * Pins the whole imported graph (every node, edge, attribute, geometry point, rule and metadata entry, through
 * {@link GraphFingerprint}) of the real extract and of every OSM fixture, as the importer gave them before it was
 * made faster: a change of the import's output must be deliberate (and raise {@link OsmImporter#READER_VERSION}).
 */
class ImportFingerprintTest {
    static Path file(String name) {
        String root = System.getProperty("robustroute.root");
        return name.startsWith("north-bayreuth") ? NorthBayreuthImportTest.data(name)
                : Path.of(root, "testdata", "osm", name);
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource({
            "north-bayreuth.osm.pbf, 2533, 6113, 1be27b62cf8ae36d3e2d045c9373107fefce0bd1d40da9335edca6f1084e047b",
            "north-bayreuth.osm.gz, 2533, 6113, bcec76236d9b421113031927dc17b6a1aa884d5e56485a7e0c0d1910d7a6c6f5",
            "access.osm, 2, 2, 381d49f1d51b17407255876f797d6d3bd9834648f7e9ded9e2775d00a98c1d3e",
            "attributes.osm, 7, 12, e9de84dceef44866da3888de1d764c05c325c39a081fb5814983728c8c5f3bdb",
            "bridge-tunnel.osm, 47, 100, 81b93911c9b25e0ae08541ce0c5022ab283cfc280cb464fbc7278634d45f8d35",
            "degenerate.osm, 2, 2, 0bc6fa912344c46469a226baa2d33b468fc9e915400c65aaa14704c0e7c86a19",
            "incline.osm, 5, 9, 3f18c5acfe83381b3990a115ea4b0fa3169627acd792c6e236647f9dc2c240ee",
            "islands.osm, 4, 10, 6e4a8b8cadec67f06e5e9d56de753936cce92c78ebdb05ae220784cb1220f067",
            "junction-split.osm, 5, 8, 2af11cd5bc0b05bc3b929618c3d3e374983d398684d9d3609a54063b76f62a8d",
            "junction-split.osm.bz2, 5, 8, b993cb8858d5a8b8aea5e3377619e15d4eb454f80c13598cc6b9e4dd391acd26",
            "maxspeed.osm, 2, 2, 64111c1e1feba1ffa9dd1b45e3eca172386e97dcf88c80dcbc15aaa0b7cc8ca2",
            "missing-node.osm, 2, 2, 0bc260341cbfe1b5a3ea241910a0bc5ed4d91cb6957fa5dd4d59344c6d201dd3",
            "oneway.osm, 2, 2, 1c1bcdff0d511e82037788182d8203ee9162bca26aeb42a45f0f6aaf3aac1337",
            "roundabout.osm, 4, 6, eab44968c428c8525e54b913fb92781960dafbab7e01719a1e0212ded4bb9a70",
            "rules-bollard.osm, 15, 30, 4424ec882bcd4a8599692f0aec8df6b60fcd77e46fd7baef20a0dc1d322a608b",
            "rules-bridge.osm, 5, 12, 76fa12c9f5dca5484b7190fb5e5e1167af1f3e4a74d6816d8344438590eeac3c",
            "rules-destination.osm, 5, 10, 0a5dd89b38854b47cd1face85c3e625f571d3ab0a65b4e726ff68bedffb180be",
            "rules-turns.osm, 15, 42, 7f4dd7e3e2469e0b0d6a74819d0a3b1c1fed4c13391569a9a1baffcc59da92c7",
            "rules-units.osm, 2, 2, e8d711641418ecce290f577ee16deefd4ef69ec3f4ce10146288f8d946db4b3e",
            "tracktypes.osm, 6, 10, d0056b4cb14d0da41fee6614b9ba45f428fb073c5a79e0f72aeae626a2d40653",
    })
    void importedGraphIsTheOnePinned(String name, int nodes, int edges, String fingerprint) {
        ImportResult r = OsmImporter.importFile(file(name), RoadConfig.load(), Progress.NONE);
        assertThat(r.graph().nodeCount()).as("nodes").isEqualTo(nodes);
        assertThat(r.graph().edgeCount()).as("edges").isEqualTo(edges);
        assertThat(GraphFingerprint.of(r)).as("fingerprint").isEqualTo(fingerprint);
    }
}
