package org.robustroute.app.cli;

import java.io.PrintWriter;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Progress;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/** The top-level {@code robustroute} command; each subcommand is its own class in this package. */
@Command(name = "robustroute", mixinStandardHelpOptions = true, version = "RobustRoute 0.1.0",
        description = "Robust vehicle route planning over roads and open terrain.",
        subcommands = {
                CommandLine.HelpCommand.class,
                ImportCommand.class,
                PreprocessCommand.class,
                InfoCommand.class,
                RouteCommand.class,
                ExportCommand.class,
                DemoCommand.class,
                BenchCommand.class,
                GuiCommand.class,
                TrafficabilityCommand.class,
                SimulateCommand.class,
        })
public final class RobustRouteCommand implements Runnable {

    @Override
    public void run() {
        throw new CommandLine.ParameterException(new CommandLine(this), "a subcommand is required");
    }

    /** @return the configured picocli command line, with user errors printed as one line and no stack trace */
    public static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new RobustRouteCommand());
        // wrong option values (a word for a number, a number out of its range) in one line, not a usage dump
        cl.setParameterExceptionHandler((ex, args) -> {
            CommandLine cmd = ex.getCommandLine();
            String message = ex.getMessage().strip();
            cmd.getErr().println("error: " + message + (message.endsWith(".") ? " " : "; ") + "see '"
                    + cmd.getCommandSpec().qualifiedName(" ") + " --help'");
            return 2;
        });
        cl.setExecutionStrategy(parsed -> {
            OptionRanges.check(parsed);
            return new CommandLine.RunLast().execute(parsed);
        });
        cl.setExecutionExceptionHandler((ex, commandLine, parseResult) -> {
            PrintWriter err = commandLine.getErr();
            Throwable t = ex;
            if (t instanceof DataException || t instanceof IllegalArgumentException) {
                err.println("error: " + t.getMessage());
                return 2;
            }
            if (t instanceof Progress.CancelledException) {
                err.println("cancelled");
                return 130;
            }
            if (t instanceof java.io.UncheckedIOException || t instanceof java.io.IOException) {
                err.println("error: " + t.getMessage());
                return 2;
            }
            err.println("internal error: " + t);
            t.printStackTrace(err);
            return 1;
        });
        return cl;
    }

    /** Runs the command line and returns the exit code. */
    public static int run(String... args) {
        return commandLine().execute(args);
    }
}
