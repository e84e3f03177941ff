package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.OutputStream;
import java.net.URL;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.jar.JarEntry;
import java.util.jar.JarOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class VehicleCatalogTest {
    @TempDir
    Path tmp;

    @Test
    void vehiclesPackagedInAJarAreListedWithThoseOfTheConfigFolder() throws Exception {
        Path jar = tmp.resolve("app.jar");
        try (JarOutputStream out = new JarOutputStream(Files.newOutputStream(jar))) {
            for (String name : new String[]{"config/vehicles/radar-truck.yaml", "config/vehicles/tracked-carrier.yaml",
                "config/vehicles/notes.txt", "config/vehicles/old/archived.yaml", "config/roads.yaml"}) {
                out.putNextEntry(new JarEntry(name));
                out.write("x: 1\n".getBytes(java.nio.charset.StandardCharsets.UTF_8));
                out.closeEntry();
            }
        }
        Path dir = Files.createDirectories(tmp.resolve("vehicles"));
        Files.writeString(dir.resolve("wheeled-scout.yaml"), "x: 1\n");
        Files.writeString(dir.resolve("radar-truck.yaml"), "x: 2\n");
        URL packaged = new URL("jar:" + jar.toUri() + "!/config/vehicles/");
        assertThat(VehicleCatalog.names(dir, packaged)).containsExactly("radar-truck", "tracked-carrier",
                "wheeled-scout");
    }

    @Test
    void theBuildsPackagedFolderListsTheProjectsVehicles() throws Exception {
        try (var files = Files.list(GuiTestSupport.root().resolve("config/vehicles"))) {
            String[] expected = files.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".yaml"))
                    .map(n -> n.substring(0, n.length() - 5)).sorted().toArray(String[]::new);
            assertThat(expected).hasSizeGreaterThan(1);
            assertThat(VehicleCatalog.names(new org.robustroute.graph.ConfigSource(null))).containsExactly(expected);
        }
    }
}
