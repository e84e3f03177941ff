package org.robustroute.graph.config;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;

/** Opens a named config file ({@code DIR/NAME.yaml} through a {@link ConfigSource}) or a file given by path. */
public final class ConfigFiles {
    private ConfigFiles() {
    }

    /** @return true when the argument names a file rather than a packaged name */
    public static boolean isPath(String nameOrPath) {
        return nameOrPath.endsWith(".yaml") || nameOrPath.endsWith(".yml") || nameOrPath.contains("/")
                || nameOrPath.contains("\\");
    }

    /**
     * @param dir  folder inside the config directory, for example {@code vehicles}
     * @param what for messages, for example {@code vehicle}
     */
    public static ConfigNode open(ConfigSource source, String dir, String nameOrPath, String what) {
        if (nameOrPath == null || nameOrPath.isBlank()) {
            throw new DataException("no " + what + " given: name one of config/" + dir + "/ or give a YAML file");
        }
        if (isPath(nameOrPath)) {
            Path p = Path.of(nameOrPath);
            if (!Files.isRegularFile(p)) {
                throw new DataException(what + " file " + p + " not found");
            }
            try {
                InputStream in = Files.newInputStream(p);
                return ConfigNode.parse(in, p.toString());
            } catch (IOException e) {
                throw new DataException(what + " file " + p + ": cannot read: " + e.getMessage(), e);
            }
        }
        String rel = dir + "/" + nameOrPath + ".yaml";
        InputStream in;
        try {
            in = source.open(rel);
        } catch (DataException e) {
            throw new DataException("unknown " + what + " '" + nameOrPath + "': " + e.getMessage()
                    + "; give a name of a file in config/" + dir + "/ or the path of a YAML file", e);
        }
        return ConfigNode.parse(in, source.describe(rel));
    }

    /** Opens a fixed config file such as {@code soils.yaml}. */
    public static ConfigNode open(ConfigSource source, String relative) {
        return ConfigNode.parse(source.open(relative), source.describe(relative));
    }

    /** @return the name part of a path or name, without .yaml */
    public static String baseName(String nameOrPath) {
        String n = Path.of(nameOrPath).getFileName().toString();
        int dot = n.lastIndexOf('.');
        return dot > 0 ? n.substring(0, dot) : n;
    }
}
