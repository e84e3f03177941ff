package org.robustroute.app.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * {@code robustroute bench ...}: performance figures, one JSON object per line on standard output, so that runs
 * can be compared. Each benchmark is its own subcommand class.
 */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = "Measure performance; prints one JSON line per figure.",
        subcommands = {
                BenchRoutingCommand.class,
                BenchPreprocessCommand.class,
                BenchAlternativesCommand.class,
                BenchWeightingCommand.class,
                BenchSimulateCommand.class,
                BenchScaleCommand.class,
        })
public final class BenchCommand implements Runnable {
    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        throw new CommandLine.ParameterException(spec.commandLine(),
                "name a benchmark: " + String.join(", ", spec.subcommands().keySet()));
    }
}
