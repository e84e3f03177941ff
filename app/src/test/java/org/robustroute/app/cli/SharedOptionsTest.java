package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The options every command shares through picocli mixins ({@link ConfigOption}, {@link GraphOption},
 * {@link EndpointOptions}, {@link ConditionsOptions}, {@link RoadblockOptions}), and the order in which the
 * configuration directory is chosen.
 */
class SharedOptionsTest {
    static final Path ROOT = Path.of(System.getProperty("robustroute.root", "."));

    @Test
    void benchHelpListsEveryBenchmark() {
        CliRun.Run r = CliRun.run("bench", "--help");
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.out()).contains("Usage: robustroute bench").contains("routing").contains("preprocess")
                .contains("alternatives").contains("weighting").contains("simulate");
    }

    @Test
    void everyCommandThatReadsConfigurationTakesConfig() {
        String[][] commands = {{"import"}, {"preprocess"}, {"route"}, {"simulate"}, {"export"}, {"trafficability"},
                {"demo"}, {"gui"}, {"bench", "routing"}, {"bench", "preprocess"}, {"bench", "alternatives"},
                {"bench", "weighting"}, {"bench", "simulate"}, {"bench", "scale"}};
        for (String[] c : commands) {
            List<String> args = new ArrayList<>(List.of(c));
            args.add("--help");
            CliRun.Run r = CliRun.run(args.toArray(String[]::new));
            assertThat(r.exit()).as(String.join(" ", c)).isZero();
            assertThat(r.out()).as(String.join(" ", c)).contains("--config=DIR");
        }
    }

    @Test
    void routingCommandsShareTheGraphEndpointAndConditionsOptions() {
        for (String c : new String[]{"route", "simulate"}) {
            CliRun.Run r = CliRun.run(c, "--help");
            assertThat(r.out()).as(c).contains("--graph=FILE").contains("--from=LAT,LON").contains("--to=LAT,LON")
                    .contains("--vehicle=NAME|FILE").contains("--weather=PRESET|FILE").contains("--threats=FILE");
        }
        assertThat(CliRun.run("simulate", "--help").out()).contains("--spacing=M").contains("--radius=M")
                .contains("--model=MODEL");
        assertThat(CliRun.run("bench", "simulate", "--help").out()).contains("--spacing=M").contains("--radius=M")
                .contains("--threats=FILE");
    }

    @Test
    void missingGraphOptionIsNamed() {
        CliRun.Run r = CliRun.run("info");
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err()).contains("Missing required option: '--graph=FILE'");
    }

    /**
     * Each of three directories overrides the truck's mass with its own value; the one trafficability prints tells
     * which directory was read. The environment variable needs a JVM of its own.
     */
    @Test
    void configOptionWinsOverSystemPropertyWhichWinsOverEnvironment(@TempDir Path tmp) throws Exception {
        Path env = truckConfig(tmp.resolve("env"), 15300);
        Path prop = truckConfig(tmp.resolve("prop"), 15600);
        Path option = truckConfig(tmp.resolve("option"), 15900);

        assertThat(trafficability(env, prop, option)).contains("vehicle radar-truck: wheeled, 15900 kg");
        assertThat(trafficability(env, prop, null)).contains("vehicle radar-truck: wheeled, 15600 kg");
        assertThat(trafficability(env, null, null)).contains("vehicle radar-truck: wheeled, 15300 kg");
    }

    /** A config directory whose only file is the default truck with another mass, kg (three equal axle loads). */
    static Path truckConfig(Path dir, int massKg) throws IOException {
        String yaml = Files.readString(ROOT.resolve("config/vehicles/radar-truck.yaml"))
                .replace("mass_kg: 15000", "mass_kg: " + massKg)
                .replace("axle_loads_kg: [5000, 5000, 5000]", "axle_loads_kg: [" + massKg / 3 + ", " + massKg / 3
                        + ", " + massKg / 3 + "]");
        assertThat(yaml).contains("mass_kg: " + massKg);
        Files.createDirectories(dir.resolve("vehicles"));
        Files.writeString(dir.resolve("vehicles/radar-truck.yaml"), yaml);
        return dir;
    }

    /** Runs {@code robustroute trafficability} in a new JVM with the given environment, property and option. */
    private static String trafficability(Path env, Path property, Path option) throws Exception {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        if (property != null) {
            cmd.add("-Drobustroute.config=" + property);
        }
        cmd.add("org.robustroute.app.Main");
        cmd.add("trafficability");
        cmd.add("--moisture-step");
        cmd.add("50");
        if (option != null) {
            cmd.add("--config");
            cmd.add(option.toString());
        }
        ProcessBuilder pb = new ProcessBuilder(cmd).redirectErrorStream(true);
        pb.environment().remove("ROBUSTROUTE_CONFIG");
        if (env != null) {
            pb.environment().put("ROBUSTROUTE_CONFIG", env.toString());
        }
        Process p = pb.start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        assertThat(p.exitValue()).as(out).isZero();
        return out;
    }
}
