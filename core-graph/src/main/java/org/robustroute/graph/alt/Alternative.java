package org.robustroute.graph.alt;

import org.robustroute.graph.routing.EdgePath;

/**
 * One route of an {@link AlternativeSet}: the best route first, then the admissible alternatives.
 *
 * @param path            the route
 * @param viaNode         the via node v of the route P(s,v) + P(v,t); for the best route the node where the two
 *                        searches met; -1 when the best route runs along a single edge
 * @param stretch         cost of this route over the cost of the best route (1 for the best), dimensionless
 * @param sharingWithBest fraction of the best route's length that this route repeats (1 for the best), 0..1
 * @param locallyOptimal  true when the route passed the T-test (true for the best route)
 * @param plateauWeight   cost of the plateau through the via node: the stretch of the route that both search trees
 *                        agree on (weighting units, seconds for time weightings); for the best route its cost
 */
public record Alternative(EdgePath path, int viaNode, double stretch, double sharingWithBest, boolean locallyOptimal,
                          double plateauWeight) {

    /** @return travel time, seconds */
    public double timeS() {
        return path.timeS();
    }

    /** @return length, metres */
    public double lengthM() {
        return path.lengthM();
    }

    /** @return cost in weighting units */
    public double weight() {
        return path.weight();
    }
}
