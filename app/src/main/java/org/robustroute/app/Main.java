package org.robustroute.app;

import org.robustroute.app.cli.RobustRouteCommand;

/** Entry point of the {@code robustroute} command. */
public final class Main {
    private Main() {
    }

    public static void main(String[] args) {
        System.exit(RobustRouteCommand.run(args));
    }
}
