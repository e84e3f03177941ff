package org.robustroute.app.gui;

import java.awt.Color;
import java.util.List;
import java.util.Locale;
import javax.swing.table.AbstractTableModel;

/**
 * Columns of the route list: colour, label, time, length, success probability, robustness index, simulation state.
 */
public final class RouteTableModel extends AbstractTableModel {
    private static final long serialVersionUID = 1L;
    private static final String[] COLUMNS = {"", "Route", "Time", "Length", "Success", "Index", "Roadblocks"};
    private static final String[] TIPS = {"Colour of the route on the map", "Label of the route",
        "Travel time under the current conditions", "Length of the route",
        "Success probability: the chance to arrive without being stopped by soft ground, a slope or a threat"
            + " (0 to 1; slope x bearing x exposure)",
        "Robustness index: 0 (fragile) to 1 (robust), the factors in the details below",
        "Roadblock simulation: median extra time of a detour, and how many blocks cut the route"};
    /** The widest text a column shows in practice, so that no figure is cut ("11.9 ..."). */
    static final String[] WIDEST = {"", "A", "88.8 min", "88.8 km", "0.888", "0.88", "+18.8 min, 88 cut"};
    /** Preferred column widths, pixels. */
    static final int[] WIDTHS = {22, 46, 62, 58, 60, 46, 110};
    private transient List<PlannedRoute> routes = List.of();

    /** Replaces the rows. */
    public void setRoutes(List<PlannedRoute> r) {
        routes = r;
        fireTableDataChanged();
    }

    @Override
    public int getRowCount() {
        return routes.size();
    }

    @Override
    public int getColumnCount() {
        return COLUMNS.length;
    }

    @Override
    public String getColumnName(int c) {
        return COLUMNS[c];
    }

    /** @return the column's tooltip: what its figures mean */
    public static String columnTip(int c) {
        return TIPS[c];
    }

    @Override
    public Class<?> getColumnClass(int c) {
        return c == 0 ? Color.class : String.class;
    }

    @Override
    public Object getValueAt(int row, int col) {
        PlannedRoute r = routes.get(row);
        return switch (col) {
            case 0 -> r.colour();
            case 1 -> r.label();
            case 2 -> formatMinutes(r.timeS());
            case 3 -> String.format(Locale.ROOT, "%.1f km", r.lengthM() / 1000);
            case 4 -> formatSuccess(r.robustness());
            case 5 -> r.robustness() == null ? "-" : String.format(Locale.ROOT, "%.2f", r.robustness().index());
            default -> simulationText(r);
        };
    }

    /** @return the success probability with three decimals (as the CLI prints it), "-" when not computed */
    static String formatSuccess(RobustnessView r) {
        return r == null || Double.isNaN(r.successProbability()) ? "-"
                : String.format(Locale.ROOT, "%.3f", r.successProbability());
    }

    static String formatMinutes(double seconds) {
        return String.format(Locale.ROOT, "%.1f min", seconds / 60);
    }

    static String simulationText(PlannedRoute r) {
        SimulationView s = r.simulation();
        if (s == null) {
            return "-";
        }
        double[] p = s.finitePenalties();
        java.util.Arrays.sort(p);
        String median = p.length == 0 ? "-" : formatMinutes(p[p.length / 2]);
        String text = "+" + median + (s.cutCount() > 0 ? ", " + s.cutCount() + " cut" : "");
        return r.stale() ? "stale: " + text : text;
    }
}
