package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.prefs.Preferences;
import org.assertj.swing.edt.GuiActionRunner;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.robustness.Conditions;

/** The conditions model loads in the background when the window is built, and says so when it cannot. */
class GuiStartupTest {
    @TempDir
    Path tmp;
    private final Preferences prefs = Preferences.userRoot().node("org/robustroute/gui-startup-" + System.nanoTime());
    private MainFrame frame;

    @AfterEach
    void close() throws Exception {
        if (frame != null) {
            GuiActionRunner.execute(() -> frame.dispose());
        }
        prefs.removeNode();
    }

    private MainFrame open(ConfigSource config) {
        frame = GuiActionRunner.execute(() -> {
            RobustRouteApp.installLookAndFeel();
            return new MainFrame(config, LocationIndex::new, new RecentFiles(prefs));
        });
        GuiTestSupport.await("the conditions model to load", 60_000, () -> frame.conditionsLoaded()
                && !frame.taskPanel().isBusy());
        return frame;
    }

    private static Path copyOfConfig(Path to) throws Exception {
        Path src = GuiTestSupport.root().resolve("config");
        try (java.util.stream.Stream<Path> files = Files.walk(src)) {
            for (Path f : files.toList()) {
                Path t = to.resolve(src.relativize(f).toString());
                if (Files.isDirectory(f)) {
                    Files.createDirectories(t);
                } else {
                    Files.copy(f, t);
                }
            }
        }
        return to;
    }

    @Test
    void theWindowOffersTheVehiclesOnceTheModelHasLoaded() {
        MainFrame f = open(GuiTestSupport.config());
        Conditions c = GuiActionRunner.execute(() -> f.conditions());
        assertThat(c).isNotNull();
        assertThat(GuiActionRunner.execute(() -> f.planningPanel().vehicleChoices()))
                .isEqualTo(VehicleCatalog.names(GuiTestSupport.config()));
        javax.swing.JComboBox<?> vehicle = GuiTestSupport.find(f, javax.swing.JComboBox.class, "vehicle");
        assertThat(GuiActionRunner.execute(() -> vehicle.isEnabled())).isTrue();
        assertThat(GuiActionRunner.execute(() -> (String) vehicle.getSelectedItem())).isEqualTo(c.vehicle().name());
    }

    @Test
    void aBrokenConditionsConfigFallsBackToFastestRoutesAndSaysWhy() throws Exception {
        Path config = copyOfConfig(tmp.resolve("config"));
        Path yaml = config.resolve("robustness.yaml");
        Files.writeString(yaml, Files.readString(yaml).replaceFirst("(?m)^bearing_criterion: terzaghi",
                "bearing_criterion: guesswork"));
        DataException why = catchThrowableOfType(() -> Conditions.load(new ConfigSource(config), null, null, null),
                DataException.class);
        assertThat(why).as("the broken file is refused by the robustness module").isNotNull();
        MainFrame f = open(new ConfigSource(config));
        assertThat(GuiActionRunner.execute(() -> f.conditions())).isNull();
        javax.swing.JLabel task = GuiTestSupport.find(f, javax.swing.JLabel.class, "taskLabel");
        assertThat(GuiActionRunner.execute(() -> task.getText())).isEqualTo(
                "Conditions model unavailable, planning plain fastest routes: " + why.getMessage());
        javax.swing.JLabel planning = GuiTestSupport.find(f, javax.swing.JLabel.class, "conditionsLabel");
        assertThat(GuiActionRunner.execute(() -> planning.getText())).startsWith("Planning: fastest, top ");
        javax.swing.JComboBox<?> vehicle = GuiTestSupport.find(f, javax.swing.JComboBox.class, "vehicle");
        assertThat(GuiActionRunner.execute(() -> vehicle.isEnabled())).isFalse();
    }
}
