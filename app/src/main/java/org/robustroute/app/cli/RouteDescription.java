package org.robustroute.app.cli;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.Graph;
import org.robustroute.graph.routing.EdgePath;

/** The roads a route takes, as consecutive stretches of one name with their lengths. */
public final class RouteDescription {

    /**
     * One stretch.
     *
     * @param name    road name and ref, or a description such as "unnamed track" or "off-road"
     * @param lengthM length of the stretch, metres
     * @param bridge  true when the stretch includes a bridge
     */
    public record Stretch(String name, double lengthM, boolean bridge) {
    }

    private RouteDescription() {
    }

    /** @return the stretches of the path in travel order */
    public static List<Stretch> of(EdgePath path) {
        Graph g = path.graph();
        List<Stretch> out = new ArrayList<>();
        String current = null;
        double len = 0;
        boolean bridge = false;
        for (EdgePath.Segment s : path.segments()) {
            int e = s.edge();
            String name = label(g, e);
            if (current != null && !current.equals(name)) {
                out.add(new Stretch(current, len, bridge));
                len = 0;
                bridge = false;
            }
            current = name;
            len += s.share() * g.length(e);
            bridge |= g.hasFlag(e, org.robustroute.graph.EdgeFlags.BRIDGE);
        }
        if (current != null) {
            out.add(new Stretch(current, len, bridge));
        }
        return out;
    }

    private static String label(Graph g, int e) {
        if (g.edgeKind(e) != EdgeKind.ROAD) {
            return "off-road";
        }
        String n = g.name(e);
        return n != null ? n : "unnamed " + g.roadClass(e).osmValue().replace('_', ' ');
    }

    /** @return one line per stretch, indented, for the console */
    public static String format(EdgePath path) {
        StringBuilder sb = new StringBuilder();
        for (Stretch s : of(path)) {
            sb.append(String.format(Locale.ROOT, "    %-48s %10s%s%n", s.name(), CliSupport.formatLength(s.lengthM()),
                    s.bridge() ? "  (bridge)" : ""));
        }
        return sb.toString();
    }
}
