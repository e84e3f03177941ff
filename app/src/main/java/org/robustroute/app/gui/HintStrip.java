package org.robustroute.app.gui;

import java.awt.Color;
import javax.swing.BorderFactory;
import javax.swing.JLabel;
import org.robustroute.app.gui.MapClicks.ClickMode;

/** The line above the map that tells what the mouse and keys do in the current mode. */
final class HintStrip extends JLabel {
    private static final long serialVersionUID = 1L;

    HintStrip() {
        setName("hintStrip");
        setOpaque(true);
        setBackground(new Color(0xFFF8E1));
        setBorder(BorderFactory.createCompoundBorder(BorderFactory.createMatteBorder(0, 0, 1, 0,
                new Color(0xE0D6B0)), BorderFactory.createEmptyBorder(3, 8, 3, 8)));
        show(ClickMode.NONE, false, false);
    }

    /** Shows the controls of the mode. */
    void show(ClickMode mode, boolean editing, boolean drawing) {
        setText(text(mode, editing, drawing));
        setToolTipText(getText());
    }

    /** @return the hint for the mode; the editor's modes come before the click modes */
    static String text(ClickMode mode, boolean editing, boolean drawing) {
        if (drawing) {
            return "Drawing: click to add checkpoints in order, drag one to move it, right-click to delete; "
                    + "Ctrl+Z / Ctrl+Y undo, redo; Save, or Esc";
        }
        if (editing) {
            return "Editing: drag a checkpoint to move it, drag the route to add one, right-click to delete; "
                    + "Ctrl+Z / Ctrl+Y undo, redo; Save, or Esc";
        }
        return switch (mode) {
            case START -> "Click the map to place the start; Esc to stop";
            case DESTINATION -> "Click the map to place the destination; Esc to stop";
            case THREAT -> "Click the map where the observer or radar is; Esc to stop";
            case NO_GO -> "Click the corners of the no-go area, then press Close; Esc to drop it";
            default -> "Click a route to select it, a point of the selected route for its detour; drag to pan, "
                    + "wheel to zoom, Home: all";
        };
    }
}
