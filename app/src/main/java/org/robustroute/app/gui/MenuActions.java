package org.robustroute.app.gui;

import java.awt.event.ActionListener;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.nio.file.Path;
import java.util.List;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JFileChooser;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.KeyStroke;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.robustroute.app.gui.map.MapLayer;
import org.robustroute.app.gui.map.MapView;

/** The menu bar of the main window: File, View and Conditions, the recent files and the layer switches. */
final class MenuActions {
    private final MainFrame frame;
    private final MapView map;
    private final RecentFiles recent;
    private final JMenu layersMenu = new JMenu("Layers");
    private final JMenu recentMenu = new JMenu("Open recent graph");
    private final JMenu recentPlansMenu = new JMenu("Open recent plan");
    private final PlanController plans;

    MenuActions(MainFrame frame, MapView map, RecentFiles recent, PlanController plans) {
        this.frame = frame;
        this.map = map;
        this.recent = recent;
        this.plans = plans;
    }

    /** @return the menu bar */
    JMenuBar build(ExportService exports, SimulationPanel simulation, ConditionsController conditions,
                   PlanningPanel planning, RouteEditActions edits) {
        JMenuBar bar = new JMenuBar();
        int ctrl = InputEvent.CTRL_DOWN_MASK;
        int ctrlShift = ctrl | InputEvent.SHIFT_DOWN_MASK;
        JMenu file = menu("File", "fileMenu", KeyEvent.VK_F);
        file.add(item("Open graph...", "openGraph", KeyStroke.getKeyStroke(KeyEvent.VK_O, ctrl),
                e -> chooseGraph())).setMnemonic(KeyEvent.VK_G);
        recentMenu.setName("recentMenu");
        recentMenu.setMnemonic(KeyEvent.VK_R);
        file.add(recentMenu);
        file.addSeparator();
        file.add(item("Open plan...", "openPlan", KeyStroke.getKeyStroke(KeyEvent.VK_O, ctrlShift),
                e -> plans.chooseAndOpen())).setMnemonic(KeyEvent.VK_O);
        recentPlansMenu.setName("recentPlansMenu");
        recentPlansMenu.setMnemonic(KeyEvent.VK_N);
        file.add(recentPlansMenu);
        file.add(item("Save plan", "savePlan", KeyStroke.getKeyStroke(KeyEvent.VK_S, ctrl), e -> plans.save()))
                .setMnemonic(KeyEvent.VK_S);
        file.add(item("Save plan as...", "savePlanAs", KeyStroke.getKeyStroke(KeyEvent.VK_S, ctrlShift),
                e -> plans.saveAs(() -> { }))).setMnemonic(KeyEvent.VK_A);
        file.addSeparator();
        file.add(item("Preprocess OSM and terrain...", "preprocess", null, e -> frame.openWizard()))
                .setMnemonic(KeyEvent.VK_P);
        JMenu export = new JMenu("Export");
        export.setMnemonic(KeyEvent.VK_E);
        export.setName("exportMenu");
        java.util.Map<ExportService.Kind, JMenuItem> exportItems = new java.util.EnumMap<>(ExportService.Kind.class);
        for (ExportService.Kind k : ExportService.Kind.values()) {
            exportItems.put(k, export.add(item(k.menuText, k.componentName, null, e -> exports.choose(k))));
        }
        // an export that has nothing current to write is greyed out with the reason, before a file is picked
        export.addMenuListener(new javax.swing.event.MenuListener() {
            @Override
            public void menuSelected(javax.swing.event.MenuEvent e) {
                exportItems.forEach((k, i) -> {
                    String why = exports.unavailable(k);
                    i.setEnabled(why == null);
                    i.setToolTipText(why);
                });
            }

            @Override
            public void menuDeselected(javax.swing.event.MenuEvent e) {
            }

            @Override
            public void menuCanceled(javax.swing.event.MenuEvent e) {
            }
        });
        file.add(export);
        file.addSeparator();
        file.add(item("Exit", "exit", KeyStroke.getKeyStroke(KeyEvent.VK_Q, ctrl), e -> frame.exit()))
                .setMnemonic(KeyEvent.VK_X);
        bar.add(file);
        refreshRecent();

        JMenu view = menu("View", "viewMenu", KeyEvent.VK_V);
        layersMenu.setName("layersMenu");
        view.add(layersMenu);
        view.add(item("Terrain rasters...", "terrainRasters", null, e -> chooseRasters()));
        view.add(item("Zoom to data", "zoomData", KeyStroke.getKeyStroke(KeyEvent.VK_HOME, 0), e -> map.zoomHome()));
        view.add(item("Zoom to routes", "zoomRoutes", null, e -> frame.zoomToRoutes()));
        view.add(simulation.penaltyMenuItem());
        bar.add(view);
        JMenu routes = menu("Routes", "routesMenu", KeyEvent.VK_R);
        routes.add(item("Generate", "generateMenuItem", KeyStroke.getKeyStroke(KeyEvent.VK_G, ctrl),
                e -> planning.generate())).setMnemonic(KeyEvent.VK_G);
        routes.add(item("Simulate all routes", "simulateMenuItem", KeyStroke.getKeyStroke(KeyEvent.VK_R, ctrl),
                e -> simulation.simulate(() -> { }))).setMnemonic(KeyEvent.VK_S);
        routes.add(item("Simulation settings...", "simulationSettingsMenuItem", null,
                e -> simulation.editSettings())).setMnemonic(KeyEvent.VK_T);
        routes.addSeparator();
        routes.add(item("Undo", "undo", KeyStroke.getKeyStroke(KeyEvent.VK_Z, ctrl), e -> edits.undo()))
                .setMnemonic(KeyEvent.VK_U);
        routes.add(item("Redo", "redo", KeyStroke.getKeyStroke(KeyEvent.VK_Y, ctrl), e -> edits.redo()))
                .setMnemonic(KeyEvent.VK_O);
        routes.add(item("Rename route...", "renameRoute", KeyStroke.getKeyStroke(KeyEvent.VK_F2, 0),
                e -> edits.renameSelected())).setMnemonic(KeyEvent.VK_N);
        routes.add(item("Delete route", "deleteRoute", KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, 0),
                e -> edits.deleteSelected())).setMnemonic(KeyEvent.VK_D);
        bar.add(routes);
        JMenu cond = menu("Conditions", "conditionsMenu", KeyEvent.VK_C);
        cond.add(item("Weather...", "weatherMenuItem", null, e -> conditions.editWeather()));
        bar.add(cond);
        return bar;
    }

    private static JMenu menu(String text, String name, int mnemonic) {
        JMenu m = new JMenu(text);
        m.setName(name);
        m.setMnemonic(mnemonic);
        return m;
    }

    private static JMenuItem item(String text, String name, KeyStroke key, ActionListener action) {
        JMenuItem i = new JMenuItem(text);
        i.setName(name);
        if (key != null) {
            i.setAccelerator(key);
        }
        i.addActionListener(action);
        return i;
    }

    /** Lists the recent graph and plan files again. */
    void refreshRecent() {
        fill(recentMenu, recent.list(), this::openRecentGraph);
        fill(recentPlansMenu, plans.recentPlans(), frame::openPlan);
    }

    private static void fill(JMenu menu, List<Path> files, java.util.function.Consumer<Path> open) {
        menu.removeAll();
        for (Path p : files) {
            JMenuItem item = new JMenuItem(p.toString());
            item.addActionListener(e -> open.accept(p));
            menu.add(item);
        }
        menu.setEnabled(!files.isEmpty());
    }

    /** Lists the map's layers again, each with a check box for its visibility. */
    void rebuildLayers() {
        layersMenu.removeAll();
        for (MapLayer l : map.layers()) {
            JCheckBoxMenuItem item = new JCheckBoxMenuItem(l.name(), l.isVisible());
            item.setName("layer." + l.name());
            item.addActionListener(e -> l.setVisible(item.isSelected()));
            layersMenu.add(item);
        }
    }

    /** Asks for a graph file and opens it (after the unsaved-changes question). */
    void chooseGraph() {
        plans.confirmThen("Open another graph", () -> {
            JFileChooser fc = new JFileChooser(recent.list().isEmpty() ? null : recent.list().get(0).toFile());
            fc.setFileFilter(new FileNameExtensionFilter("RobustRoute graph (*.rrg)", "rrg"));
            if (fc.showOpenDialog(frame) == JFileChooser.APPROVE_OPTION) {
                frame.openGraph(fc.getSelectedFile().toPath());
            }
        });
    }

    /** Opens a recent graph file after the unsaved-changes question. */
    void openRecentGraph(Path file) {
        plans.confirmThen("Open another graph", () -> frame.openGraph(file));
    }

    /** Asks for the two rasters and shows them. */
    void chooseRasters() {
        JFileChooser fc = new JFileChooser();
        fc.setDialogTitle("Elevation raster for the hillshade (Cancel to skip)");
        Path dem = fc.showOpenDialog(frame) == JFileChooser.APPROVE_OPTION ? fc.getSelectedFile().toPath() : null;
        fc.setDialogTitle("Land-class raster, LAS codes (Cancel to skip)");
        Path cls = fc.showOpenDialog(frame) == JFileChooser.APPROVE_OPTION ? fc.getSelectedFile().toPath() : null;
        frame.showRasters(dem, cls);
    }

    /** Runs the action on Esc anywhere in the window. */
    static void onEscape(javax.swing.JRootPane root, Runnable action) {
        root.getInputMap(javax.swing.JComponent.WHEN_IN_FOCUSED_WINDOW).put(KeyStroke.getKeyStroke("ESCAPE"),
                "leaveMode");
        root.getActionMap().put("leaveMode", new javax.swing.AbstractAction() {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(java.awt.event.ActionEvent e) {
                action.run();
            }
        });
    }

    /** The split pane takes Home and End for its divider; in this window Home is View > Zoom to data. */
    static void freeHomeKey(javax.swing.JSplitPane split) {
        for (String key : new String[]{"HOME", "END", "ctrl HOME", "ctrl END"}) {
            split.getInputMap(javax.swing.JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT)
                    .put(KeyStroke.getKeyStroke(key), "none");
        }
    }
}
