package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.app.gui.MainFrame;

/** {@code robustroute gui} opens the desktop application with the configuration of {@code --config}. */
class GuiCommandTest {
    @Test
    void guiOpensTheWindowWithTheGivenConfigAndEndsWhenItCloses(@TempDir Path tmp) throws Exception {
        Path config = SharedOptionsTest.truckConfig(tmp.resolve("config"), 15900);
        OpenedWindow w = OpenedWindow.start("gui", "--config", config.toString());
        MainFrame frame = w.awaitWindow(60);
        // the default vehicle came from the directory: the packaged truck weighs 15000 kg
        assertThat(frame.conditions().vehicle().massKg()).isEqualTo(15900);
        CliRun.Run r = w.close(frame, 30);
        assertThat(r.exit()).as(r.err()).isZero();
    }
}
