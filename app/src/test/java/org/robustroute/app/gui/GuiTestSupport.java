package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.function.BooleanSupplier;
import javax.imageio.ImageIO;
import org.assertj.swing.edt.GuiActionRunner;
import org.robustroute.graph.ConfigSource;

/** Paths, waiting and screenshots for the GUI tests. */
final class GuiTestSupport {
    private GuiTestSupport() {
    }

    /** @return the repository root (set by surefire) */
    static Path root() {
        String r = System.getProperty("robustroute.root");
        assertThat(r).as("system property robustroute.root (set by surefire)").isNotNull();
        return Path.of(r);
    }

    /** @return the shared data folder; fails clearly when it is missing */
    static Path data(String file) {
        Path p = root().resolve("../shared/data").resolve(file).normalize();
        assertThat(p).as("test data " + file + " (the shared North Bayreuth data set)").isRegularFile();
        return p;
    }

    static ConfigSource config() {
        return new ConfigSource(root().resolve("config"));
    }

    /** @return BUILD_DIR/screenshots, where BUILD_DIR is the build directory holding the test classes */
    static Path screenshotDir() {
        try {
            Path classes = Path.of(GuiTestSupport.class.getProtectionDomain().getCodeSource().getLocation().toURI());
            Path dir = classes.getParent().resolve("screenshots");
            Files.createDirectories(dir);
            return dir;
        } catch (URISyntaxException | IOException e) {
            throw new IllegalStateException("cannot make the screenshot folder", e);
        }
    }

    /** Waits until the condition (evaluated on the event thread) holds. */
    static void await(String what, long timeoutMs, BooleanSupplier condition) {
        long end = System.currentTimeMillis() + timeoutMs;
        while (System.currentTimeMillis() < end) {
            if (GuiActionRunner.execute(condition::getAsBoolean)) {
                return;
            }
            try {
                Thread.sleep(50);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException(e);
            }
        }
        throw new AssertionError("timed out after " + timeoutMs + " ms waiting for " + what);
    }

    /** @return the component of the type and name inside the container (searched on the event thread) */
    static <T extends java.awt.Component> T find(java.awt.Container in, Class<T> type, String name) {
        T found = GuiActionRunner.execute(() -> findIn(in, type, name));
        assertThat(found).as(type.getSimpleName() + " named " + name).isNotNull();
        return found;
    }

    private static <T extends java.awt.Component> T findIn(java.awt.Container in, Class<T> type, String name) {
        for (java.awt.Component c : in.getComponents()) {
            if (type.isInstance(c) && name.equals(c.getName())) {
                return type.cast(c);
            }
            if (c instanceof java.awt.Container k) {
                T t = findIn(k, type, name);
                if (t != null) {
                    return t;
                }
            }
        }
        return null;
    }

    /** Captures the screen area of the frame (dialogs in front included) as BUILD_DIR/screenshots/NAME.png. */
    static Path screenshot(java.awt.Window window, String name) {
        if (window instanceof MainFrame f) {
            await("the map layers to be drawn", 30_000, () -> !f.mapView().isRendering());
        }
        try {
            Thread.sleep(300);  // let the last repaint reach the screen
            Rectangle r = GuiActionRunner.execute(() -> window.getBounds());
            BufferedImage img = new Robot().createScreenCapture(r);
            Path out = screenshotDir().resolve(name + ".png");
            ImageIO.write(img, "png", out.toFile());
            return out;
        } catch (Exception e) {
            throw new UncheckedIOException(new IOException("screenshot " + name + " failed: " + e, e));
        }
    }
}
