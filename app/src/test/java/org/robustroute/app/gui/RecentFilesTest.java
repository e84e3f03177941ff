package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.prefs.Preferences;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

class RecentFilesTest {
    private final Preferences node = Preferences.userRoot().node("org/robustroute/recent-test-" + System.nanoTime());

    @AfterEach
    void drop() throws Exception {
        node.removeNode();
    }

    @Test
    void newestFirstWithoutDuplicatesAndAtMostMax() {
        RecentFiles r = new RecentFiles(node);
        for (int i = 0; i < RecentFiles.MAX + 3; i++) {
            r.add(Path.of("/data/g" + i + ".rrg"));
        }
        r.add(Path.of("/data/g5.rrg"));
        assertThat(r.list()).hasSize(RecentFiles.MAX);
        assertThat(r.list().get(0)).isEqualTo(Path.of("/data/g5.rrg"));
        assertThat(r.list()).doesNotHaveDuplicates().doesNotContain(Path.of("/data/g0.rrg"));
        // a second store on the same node sees the same list: it is remembered, not held in memory
        assertThat(new RecentFiles(node).list()).isEqualTo(r.list());
    }
}
