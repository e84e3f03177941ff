package org.robustroute.app.gui;

import java.awt.Dimension;
import java.awt.Font;
import java.util.function.Consumer;
import javax.swing.JEditorPane;
import javax.swing.JScrollPane;
import javax.swing.event.HyperlinkEvent;
import javax.swing.text.BadLocationException;
import javax.swing.text.Document;
import org.robustroute.app.gui.map.LatLon;

/**
 * The details box under the route list: the selected route in plain words ({@link RouteDetailsHtml}) with its
 * "show on map" links, or a plain text (a clicked sample, a hint). Event thread only.
 */
final class RouteDetailsPane extends JScrollPane {
    private static final long serialVersionUID = 1L;

    private final JEditorPane details = new JEditorPane("text/html", "");
    private transient Consumer<LatLon> showOnMap = p -> { };

    RouteDetailsPane() {
        details.setName("routeDetails");
        details.setEditable(false);
        details.putClientProperty(JEditorPane.HONOR_DISPLAY_PROPERTIES, Boolean.TRUE);
        details.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        details.addHyperlinkListener(e -> {
            if (e.getEventType() == HyperlinkEvent.EventType.ACTIVATED) {
                followLink(e.getDescription());
            }
        });
        setViewportView(details);
        setPreferredSize(new Dimension(340, 190));
    }

    /** Centres the map on a place when a "show on map" link is followed. */
    void onShowOnMap(Consumer<LatLon> action) {
        showOnMap = action;
    }

    private void followLink(String href) {
        if (href != null && href.startsWith("show:")) {
            showOnMap.accept(LatLon.parse(href.substring(5)));
        }
    }

    /** Shows a plain text. */
    void setText(String text) {
        setHtml(RouteDetailsHtml.escape(text).replace("\n", "<br>"));
    }

    /**
     * Shows the route's details.
     *
     * @param defaultReason why it is the default route of the last Generate, or null when it is not
     */
    void show(PlannedRoute r, String defaultReason) {
        setHtml(RouteDetailsHtml.of(r, defaultReason));
    }

    private void setHtml(String body) {
        details.setText("<html><body style='font-family: sans-serif; font-size: 11pt'>" + body + "</body></html>");
        details.setCaretPosition(0);
    }

    /** @return the details as the operator reads them, without markup (tests read it) */
    String text() {
        try {
            Document d = details.getDocument();
            return d.getText(0, d.getLength()).strip();
        } catch (BadLocationException e) {
            throw new IllegalStateException(e);
        }
    }
}
