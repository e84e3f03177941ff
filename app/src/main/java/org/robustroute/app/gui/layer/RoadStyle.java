package org.robustroute.app.gui.layer;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Stroke;
import org.robustroute.graph.RoadClass;

/** Colour, width and the coarsest scale at which a road class is still drawn. */
enum RoadStyle {
    MAJOR(new Color(0xE46D5C), 4.0f, 1000),
    PRIMARY(new Color(0xF0A04B), 3.5f, 300),
    SECONDARY(new Color(0xE8C547), 3.0f, 120),
    TERTIARY(new Color(0xC9B47A), 2.5f, 60),
    MINOR(new Color(0x9A9A9A), 1.6f, 25),
    TRACK(new Color(0x9C6B3C), 1.2f, 12);

    final Color color;
    final Stroke stroke;
    /** Projected metres per pixel above which the class is left out (it would only be noise). */
    final double maxScale;

    RoadStyle(Color color, float width, double maxScale) {
        this.color = color;
        this.stroke = new BasicStroke(width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND);
        this.maxScale = maxScale;
    }

    static RoadStyle of(RoadClass c) {
        return switch (c) {
            case MOTORWAY, MOTORWAY_LINK, TRUNK, TRUNK_LINK -> MAJOR;
            case PRIMARY, PRIMARY_LINK -> PRIMARY;
            case SECONDARY, SECONDARY_LINK -> SECONDARY;
            case TERTIARY, TERTIARY_LINK -> TERTIARY;
            case TRACK -> TRACK;
            default -> MINOR;
        };
    }
}
