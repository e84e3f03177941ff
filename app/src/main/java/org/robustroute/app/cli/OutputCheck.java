package org.robustroute.app.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.robustroute.graph.DataException;
import org.robustroute.graph.util.OutputPaths;

/**
 * The check every command that writes files makes before its work: each output can be written (its directory
 * exists, it is no directory), none is one of the inputs (also through a link), and no two outputs are one file.
 * A command that takes minutes must not fail at its end for a typo in an output path, nor overwrite its input.
 */
final class OutputCheck {
    private record Labelled(String label, Path path) {
    }

    private final List<Labelled> inputs = new ArrayList<>();
    private final List<Labelled> outputs = new ArrayList<>();

    /** Adds an input file; null (an option not given) is ignored. */
    OutputCheck input(String label, Path file) {
        if (file != null) {
            inputs.add(new Labelled(label, file));
        }
        return this;
    }

    /** Adds input files given under one option. */
    OutputCheck inputs(String label, List<Path> files) {
        for (Path f : files) {
            input(label, f);
        }
        return this;
    }

    /** Adds an output file; null (an option not given) is ignored. */
    OutputCheck output(String label, Path file) {
        if (file != null) {
            outputs.add(new Labelled(label, file));
        }
        return this;
    }

    /** @throws DataException naming the option and file of the first problem */
    void check() {
        for (int i = 0; i < outputs.size(); i++) {
            Labelled out = outputs.get(i);
            OutputPaths.requireWritable(out.path(), out.label());
            for (Labelled in : inputs) {
                OutputPaths.requireDistinct(out.path(), out.label(), in.path(), in.label());
            }
            for (int j = 0; j < i; j++) {
                Labelled other = outputs.get(j);
                if (OutputPaths.resolve(out.path(), out.label()).equals(OutputPaths.resolve(other.path(),
                        other.label()))) {
                    throw new DataException(out.label() + " " + out.path() + " is the same file as " + other.label()
                            + " " + other.path() + "; give each output its own path");
                }
            }
        }
    }
}
