package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;
import picocli.CommandLine.Model.OptionSpec;

class OptionRangesTest {
    private static final Set<Class<?>> NUMBERS = Set.of(int.class, long.class, double.class, float.class,
            Integer.class, Long.class, Double.class, Float.class);

    private static void collect(CommandLine cl, List<CommandLine> out) {
        out.add(cl);
        for (CommandLine sub : cl.getSubcommands().values()) {
            collect(sub, out);
        }
    }

    /** Asserts exit code 2 and exactly this one line on the error output. */
    private static void assertRefused(CliRun.Run r, String line) {
        assertThat(r.err().strip()).isEqualTo(line);
        assertThat(r.exit()).isEqualTo(2);
    }

    @Test
    void everyNumericOptionHasARangeThatItsHelpStates() {
        List<CommandLine> all = new ArrayList<>();
        collect(RobustRouteCommand.commandLine(), all);
        int checked = 0;
        for (CommandLine cl : all) {
            for (OptionSpec o : cl.getCommandSpec().options()) {
                boolean numbers = NUMBERS.contains(o.type()) || (java.util.Collection.class.isAssignableFrom(o.type())
                        && o.auxiliaryTypes().length > 0 && NUMBERS.contains(o.auxiliaryTypes()[0]));
                if (!numbers || o.longestName().equals("--seed")) {
                    continue;
                }
                Range r = OptionRanges.of(o);
                String where = cl.getCommandSpec().qualifiedName(" ") + " " + o.longestName();
                assertThat(r).as(where + " has a @Range").isNotNull();
                assertThat(String.join(" ", o.description()).replace("%%", "%")).as(where + " help")
                        .contains(OptionRanges.text(r));
                checked++;
            }
        }
        assertThat(checked).isGreaterThanOrEqualTo(28);
    }

    @Test
    void negativeAlternativesAreRefusedBeforeAnyWork() {
        assertRefused(CliRun.run("route", "--graph", "none.rrg", "--from", "50,11", "--to", "50,11",
                "--alternatives", "-1"), "error: --alternatives -1 is outside the allowed range 0 .. 10; see"
                + " 'robustroute route --help'");
        assertRefused(CliRun.run("simulate", "--graph", "none.rrg", "--from", "50,11", "--to", "50,11",
                "--alternatives", "-3", "--out", "r.json"), "error: --alternatives -3 is outside the allowed range"
                + " 0 .. 10; see 'robustroute simulate --help'");
    }

    @Test
    void benchmarkOfNoPairsIsRefused() {
        for (String pairs : new String[] {"0", "-5"}) {
            assertRefused(CliRun.run("bench", "routing", "--graph", "none.rrg", "--pairs", pairs), "error: --pairs "
                    + pairs + " is outside the allowed range 1 .. 1000000; see 'robustroute bench routing --help'");
        }
    }

    @Test
    void tinyMoistureStepIsRefusedInsteadOfPrintingForever() {
        assertRefused(CliRun.run("trafficability", "--moisture-step", "1e-9"), "error: --moisture-step 1.0E-9 is"
                + " outside the allowed range 0.1 .. 50 %; see 'robustroute trafficability --help'");
    }

    @Test
    void notANumberIsRefusedForEveryNumericOption() {
        assertRefused(CliRun.run("route", "--graph", "none.rrg", "--from", "50,11", "--to", "50,11",
                "--max-stretch", "NaN"), "error: --max-stretch NaN is not a number; give one in 1 .. 10; see"
                + " 'robustroute route --help'");
        assertRefused(CliRun.run("preprocess", "--osm", "x.osm", "--classes-from-osm", "--class-pixel", "-5",
                "--out", "x.rrg"), "error: --class-pixel -5 is outside the allowed range 0.5 .. 1000 m; see"
                + " 'robustroute preprocess --help'");
        assertRefused(CliRun.run("simulate", "--graph", "none.rrg", "--from", "50,11", "--to", "50,11",
                "--radius", "Infinity", "--out", "r.json"), "error: --radius Infinity is not a number; give one in"
                + " 0 .. 10000 m; see 'robustroute simulate --help'");
    }

    @Test
    void wordForANumberIsOneLineWithAPointerToHelp() {
        assertRefused(CliRun.run("route", "--graph", "none.rrg", "--from", "50,11", "--to", "50,11",
                "--alternatives", "abc"), "error: Invalid value for option '--alternatives': 'abc' is not an int;"
                + " see 'robustroute route --help'");
        CliRun.Run r = CliRun.run("simulate", "--graph", "none.rrg", "--threads", "x");
        assertThat(r.err().lines().count()).isEqualTo(1);
        assertThat(r.err()).endsWith("see 'robustroute simulate --help'" + System.lineSeparator());
    }

    @Test
    void boxWithNotANumberOrOffTheEarthIsRefused() {
        assertRefused(CliRun.run("export", "--graph", "none.rrg", "--geojson", "e.geojson", "--bbox",
                "NaN,50,11.6,50.1"), "error: bounding box 'NaN,50,11.6,50.1' must hold numbers with longitudes in"
                + " -180 .. 180 and latitudes in -90 .. 90 (is the order MINLON,MINLAT,MAXLON,MAXLAT?)");
        assertRefused(CliRun.run("export", "--graph", "none.rrg", "--geojson", "e.geojson", "--bbox",
                "500,50,600,50.1"), "error: bounding box '500,50,600,50.1' must hold numbers with longitudes in"
                + " -180 .. 180 and latitudes in -90 .. 90 (is the order MINLON,MINLAT,MAXLON,MAXLAT?)");
    }
}
