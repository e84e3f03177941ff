package org.robustroute.graph.util;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.regex.Pattern;
import org.robustroute.graph.DataException;

/**
 * Where an output really goes and what must not happen to it: a symbolic link is followed to the file it names
 * (which is then replaced, the link kept); a device or FIFO is written directly; an output must not be one of the
 * inputs; temporary files that an interrupted write of the same output left behind are removed.
 */
public final class OutputPaths {
    /** Symbolic links followed at most, as the operating system does. */
    private static final int MAX_LINKS = 40;

    private OutputPaths() {
    }

    /**
     * @return the path the output's bytes end up at: the target itself, or for a symbolic link (also one whose
     *         file does not exist yet) the file it names, absolute
     * @throws DataException for a loop of links
     */
    public static Path resolve(Path target, String what) {
        Path p = target.toAbsolutePath().normalize();
        for (int i = 0; i < MAX_LINKS; i++) {
            if (!Files.isSymbolicLink(p)) {
                return p;
            }
            try {
                p = p.resolveSibling(Files.readSymbolicLink(p)).toAbsolutePath().normalize();
            } catch (IOException e) {
                throw new DataException(what + " " + target + ": cannot follow its symbolic link (" + e.getMessage()
                        + ")", e);
            }
        }
        throw new DataException(what + " " + target + " is a loop of symbolic links; give a file path");
    }

    /** @return true when the path exists and is neither a regular file nor a directory: a device, FIFO, socket */
    public static boolean isSpecial(Path resolved) {
        return Files.exists(resolved) && !Files.isRegularFile(resolved) && !Files.isDirectory(resolved);
    }

    /**
     * Refuses to write an output over an input: the same file under another name, through a symbolic or a hard
     * link, counts as the same.
     *
     * @param outputLabel for example {@code --out}
     * @param inputLabel  for example {@code --osm}
     * @throws DataException when the output is the input
     */
    public static void requireDistinct(Path output, String outputLabel, Path input, String inputLabel) {
        if (output == null || input == null || !Files.exists(output) || !Files.exists(input)) {
            return;
        }
        boolean same;
        try {
            same = Files.isSameFile(output, input);
        } catch (IOException e) {
            same = false;
        }
        if (same) {
            throw new DataException(outputLabel + " " + output + " is the same file as " + inputLabel + " " + input
                    + "; writing it would destroy the input: choose another output path");
        }
    }

    /**
     * Checks before any work that the output can be written: its directory exists and it is not a directory.
     *
     * @param label for example {@code --write-classes}
     */
    public static void requireWritable(Path output, String label) {
        Path real = resolve(output, label);
        Path dir = real.getParent();
        if (dir == null || !Files.isDirectory(dir)) {
            throw new DataException(label + " " + output + ": directory " + dir + " does not exist; create it first"
                    + " or choose another output path");
        }
        if (Files.isDirectory(real)) {
            throw new DataException(label + " " + output + " is a directory; give a file path inside it");
        }
    }

    /**
     * Removes what interrupted writes of this output left behind: {@code .NAME.DIGITS.tmp} (and
     * {@code NAME.DIGITS.rrg.tmp} of graph files written before); call only while holding the output's lock, so
     * that no running writer's temporary file is taken.
     *
     * @return the number of files removed
     */
    static int removeStaleTemporaries(Path resolved) {
        Path dir = resolved.getParent();
        String name = resolved.getFileName().toString();
        Pattern ours = Pattern.compile("(\\." + Pattern.quote(name) + "\\.\\d+\\.tmp)|(" + Pattern.quote(name)
                + "\\.\\d+\\.rrg\\.tmp)");
        int removed = 0;
        try (DirectoryStream<Path> files = Files.newDirectoryStream(dir)) {
            for (Path f : files) {
                if (ours.matcher(f.getFileName().toString()).matches()
                        && Files.isRegularFile(f, LinkOption.NOFOLLOW_LINKS)) {
                    Files.deleteIfExists(f);
                    removed++;
                }
            }
        } catch (IOException e) {
            // leftovers stay; the write itself does not depend on them
        }
        return removed;
    }
}
