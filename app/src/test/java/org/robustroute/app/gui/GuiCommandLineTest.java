package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;
import org.robustroute.app.cli.RobustRouteCommand;
import picocli.CommandLine;

/** {@code robustroute gui} is registered and refuses a missing graph file with a one-line message. */
class GuiCommandLineTest {
    @Test
    void guiWithAMissingGraphFileSaysSoWithoutAStackTrace() {
        CommandLine cl = RobustRouteCommand.commandLine();
        assertThat(cl.getSubcommands()).containsKey("gui");
        StringWriter err = new StringWriter();
        cl.setErr(new PrintWriter(err));
        int code = cl.execute("gui", "--graph", "no-such-graph.rrg");
        assertThat(code).isEqualTo(2);
        assertThat(err.toString().trim()).startsWith("error: ").contains("no-such-graph.rrg")
                .doesNotContain("\tat ");
    }
}
