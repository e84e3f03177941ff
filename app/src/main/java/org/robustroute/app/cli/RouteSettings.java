package org.robustroute.app.cli;

import java.util.concurrent.ExecutionException;
import java.util.concurrent.FutureTask;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.Vehicle;
import org.robustroute.robustness.config.VehicleLoader;
import org.robustroute.graph.util.TaskFailures;

/**
 * The config files the route command reads before it routes, read in the order the command uses them: routing,
 * roads, then the conditions (vehicle, weather, threats) when asked for, else the vehicle whose road rules bind.
 * None needs the graph, so {@link #readAhead} reads them on a thread of their own while the graph loads: on a
 * large graph both take about a second, most of it for the first YAML file (the parser's classes load and warm
 * up). The command reports the failures in the order it used to meet them: any of the graph's, then those of
 * these files; the road rules' vehicle is loaded last, after the weighting is set up, so its failure is kept for
 * {@link #vehicle()}.
 *
 * @param conditions     the conditions, or null when none were asked for
 * @param rulesVehicle   the vehicle of the road rules (the conditions' when given), or null when loading it failed
 * @param vehicleFailure why loading the rules' vehicle failed, or null
 */
record RouteSettings(ConfigSource source, RoutingConfig routing, RoadSpeeds roads, Conditions conditions,
                     Vehicle rulesVehicle, RuntimeException vehicleFailure) {

    /** Reads the settings now, on this thread. */
    static RouteSettings read(ConfigOption config, ConditionsOptions options, boolean conditionsWanted) {
        ConfigSource cs = config.source();
        RoutingConfig rc = RoutingConfig.load(cs);
        RoadSpeeds roads = RoadConfig.load(cs);
        Conditions c = conditionsWanted ? options.load(cs) : null;
        if (c != null) {
            return new RouteSettings(cs, rc, roads, c, c.vehicle(), null);
        }
        try {
            return new RouteSettings(cs, rc, roads, null, VehicleLoader.load(cs, options.vehicle() != null
                    ? options.vehicle() : VehicleLoader.DEFAULT), null);
        } catch (RuntimeException e) {
            return new RouteSettings(cs, rc, roads, null, null, e);
        }
    }

    /** @return the vehicle of the road rules; throws what loading it threw */
    Vehicle vehicle() {
        if (vehicleFailure != null) {
            throw vehicleFailure;
        }
        return rulesVehicle;
    }

    /** Settings being read on a daemon thread; {@link #get} waits for them. */
    static final class Ahead {
        private final FutureTask<RouteSettings> task;

        private Ahead(FutureTask<RouteSettings> task) {
            this.task = task;
        }

        /** @return the settings as {@link #get} will give them, its reading started on a thread of its own */
        static Ahead readAhead(ConfigOption config, ConditionsOptions options, boolean conditionsWanted) {
            FutureTask<RouteSettings> t = new FutureTask<>(() -> read(config, options, conditionsWanted));
            Thread thread = new Thread(t, "route-settings");
            thread.setDaemon(true);
            thread.start();
            return new Ahead(t);
        }

        /** @return the settings; throws what reading them threw (a DataException naming the file and field) */
        RouteSettings get() {
            try {
                return task.get();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted while reading the settings", e);
            } catch (ExecutionException e) {
                throw TaskFailures.unwrap(e);
            }
        }
    }
}
