package org.robustroute.app.gui;

import java.awt.Color;
import java.awt.Component;
import java.awt.event.MouseEvent;
import javax.swing.JTable;
import javax.swing.ListSelectionModel;
import javax.swing.table.DefaultTableCellRenderer;
import javax.swing.table.JTableHeader;

/**
 * The route list: one row per listed route ({@link RouteTableModel}), the colour as a swatch, each column title
 * with a tooltip saying what its figures mean. Single selection. Event thread only.
 */
final class RouteTable extends JTable {
    private static final long serialVersionUID = 1L;

    private final RouteTableModel rows;

    RouteTable() {
        this(new RouteTableModel());
    }

    private RouteTable(RouteTableModel rows) {
        super(rows);
        this.rows = rows;
        setName("routeTable");
        setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        setRowHeight(22);
        getColumnModel().getColumn(0).setMaxWidth(RouteTableModel.WIDTHS[0]);
        for (int c = 1; c < RouteTableModel.WIDTHS.length; c++) {
            getColumnModel().getColumn(c).setPreferredWidth(RouteTableModel.WIDTHS[c]);
            getColumnModel().getColumn(c).setMinWidth(RouteTableModel.WIDTHS[c] * 3 / 4);
        }
        setTableHeader(new JTableHeader(getColumnModel()) {
            private static final long serialVersionUID = 1L;

            @Override
            public String getToolTipText(MouseEvent e) {
                int c = columnAtPoint(e.getPoint());
                return c < 0 ? null : RouteTableModel.columnTip(convertColumnIndexToModel(c));
            }
        });
        // no column narrower than its title or its widest figure: a cut "Succ..." or "11.9 ..." says nothing; the
        // last column (roadblocks) takes what is left
        java.awt.FontMetrics fm = getFontMetrics(getFont());
        for (int c = 1; c < getColumnCount(); c++) {
            javax.swing.table.TableColumn col = getColumnModel().getColumn(c);
            int title = getTableHeader().getDefaultRenderer().getTableCellRendererComponent(this,
                    col.getHeaderValue(), false, false, -1, c).getPreferredSize().width + 6;
            int figure = c == getColumnCount() - 1 ? 0 : fm.stringWidth(RouteTableModel.WIDEST[c]) + 8;
            int min = Math.max(title, figure);
            col.setMinWidth(min);
            col.setPreferredWidth(Math.max(col.getPreferredWidth(), min));
            if (c < getColumnCount() - 1) {
                col.setMaxWidth(Math.max(col.getPreferredWidth(), min) + 12);  // the rest goes to the last column
            }
        }
        setDefaultRenderer(Color.class, new DefaultTableCellRenderer() {
            private static final long serialVersionUID = 1L;

            @Override
            public Component getTableCellRendererComponent(JTable t, Object v, boolean sel, boolean focus, int r,
                                                           int c) {
                super.getTableCellRendererComponent(t, "", sel, focus, r, c);
                setBackground((Color) v);
                return this;
            }
        });
    }

    /** Replaces the rows. */
    void setRoutes(java.util.List<PlannedRoute> routes) {
        rows.setRoutes(routes);
    }
}
