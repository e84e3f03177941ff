package org.robustroute.app.gui;

import java.util.List;
import java.util.Locale;
import org.robustroute.app.gui.map.LatLon;

/**
 * The details of a route as HTML for the details box: time and length, the robustness index in words, and what
 * could stop the vehicle where and why ({@link RouteFindings}), each place with a "show on map" link
 * ({@code show:LAT, LON}). Numbers carry units; no internal ids.
 */
final class RouteDetailsHtml {
    private RouteDetailsHtml() {
    }

    /**
     * @param defaultReason why the route is the default of the last Generate, or null when it is not
     * @return the body HTML of the route's details
     */
    static String of(PlannedRoute r, String defaultReason) {
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "<b>Route %s</b>: %s, %.2f km, %d checkpoints", escape(r.label()),
                RouteTableModel.formatMinutes(r.timeS()), r.lengthM() / 1000, r.checkpoints().size()));
        if (defaultReason != null) {
            sb.append("<br><i>").append(escape(defaultReason)).append("</i>");
        }
        RobustnessView rob = r.robustness();
        if (rob != null) {
            if (!Double.isNaN(rob.successProbability())) {
                sb.append(String.format(Locale.ROOT, "<br><b>Success probability %.3f</b>: the chance to arrive "
                        + "without being stopped by soft ground, a slope or a threat.", rob.successProbability()));
            }
            sb.append(String.format(Locale.ROOT, "<br>Robustness index %.2f (0 fragile, 1 robust)%s.", rob.index(),
                    r.stale() ? ", with the re-route factor of an older simulation" : ""));
            List<RouteFindings.Finding> findings = new java.util.ArrayList<>(rob.findings());
            if (r.simulation() != null && r.simulation().source() != null) {
                findings.add(RouteFindings.reroute(r.simulation().source()));
            }
            if (!findings.isEmpty()) {
                sb.append("<br>What could stop the vehicle:<ul style='margin-left: 14px'>");
                for (RouteFindings.Finding f : findings) {
                    sb.append(String.format(Locale.ROOT, "<li><b>%s</b> (%.0f %% chance to pass): %s",
                            escape(f.title()), 100 * f.chance(), escape(f.text())));
                    if (f.hasPlace()) {
                        sb.append(" <a href='show:").append(new LatLon(f.lat(), f.lon()).format())
                                .append("'>show on map</a>");
                    }
                    sb.append("</li>");
                }
                sb.append("</ul>");
            }
        }
        if (r.simulation() != null) {
            sb.append("Roadblock simulation: ").append(escape(RouteTableModel.simulationText(r)))
                    .append(" (median extra time of a detour").append(r.simulation().cutCount() > 0
                            ? ", blocks that cut the route)" : ")").append('.');
        }
        return sb.toString();
    }

    /** @return the text with HTML's special characters escaped */
    static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("'", "&#39;");
    }
}
