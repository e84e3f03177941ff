package org.robustroute.app.gui;

import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;

/** Makes the weighting routes are planned with, from the current vehicle and conditions. */
public interface WeightingFactory {
    /** @return the weighting over the graph; called off the event thread */
    Weighting create(Graph graph);

    /** @return a short description for the status line, for example "fastest, 90 km/h" */
    String describe();
}
