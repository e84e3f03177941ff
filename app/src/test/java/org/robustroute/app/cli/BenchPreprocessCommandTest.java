package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code robustroute bench preprocess} on a small generated raster (the North Bayreuth case is the same code). */
class BenchPreprocessCommandTest {
    @Test
    void generatedRasterGivesOneJsonLinePerFigureWithConsistentCounts(@TempDir Path tmp) throws Exception {
        CliRun.Run r = CliRun.run("bench", "preprocess", "--only-large", "--size", "400", "--pixel", "2", "--tmp",
                tmp.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        Map<String, JsonNode> figure = new LinkedHashMap<>();
        for (String line : r.out().strip().split("\\R")) {
            JsonNode n = new ObjectMapper().readTree(line);
            assertThat(n.get("bench").asText()).isEqualTo("preprocess");
            assertThat(n.get("case").asText()).isEqualTo("generated-400x400");
            figure.put(n.get("metric").asText(), n);
        }
        assertThat(figure).containsOnlyKeys("generate_s", "terrain_s", "megapixels_per_s", "peak_heap_mb", "nodes",
                "edges");
        // the elevation and the class raster, 400 x 400 pixels each, decoded once
        assertThat(figure.get("megapixels_per_s").get("megapixels_decoded").asDouble()).isEqualTo(0.32);
        assertThat(figure.get("terrain_s").get("value").asDouble()).isPositive();
        JsonNode nodes = figure.get("nodes");
        assertThat(nodes.get("value").asInt()).isEqualTo(nodes.get("terrain_nodes").asInt()
                + nodes.get("road_nodes").asInt());
        // an 800 m square on the 20 m grid of config/terrain.yaml: at most 41 x 41 terrain nodes
        assertThat(nodes.get("terrain_nodes").asInt()).isBetween(800, 41 * 41);
        JsonNode edges = figure.get("edges");
        assertThat(edges.get("value").asInt()).isGreaterThanOrEqualTo(edges.get("terrain_edges").asInt()
                + edges.get("link_edges").asInt());
        assertThat(edges.get("terrain_edges").asInt()).isGreaterThan(4 * nodes.get("terrain_nodes").asInt());
        // --tmp keeps the generated rasters
        assertThat(tmp.resolve("synthetic-dem.tif")).isRegularFile();
        assertThat(tmp.resolve("synthetic-classes.tif")).isRegularFile();
    }
}
