package org.robustroute.app.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.Window;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.ButtonGroup;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JRadioButton;
import javax.swing.JTextArea;
import javax.swing.JTextField;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.terrain.TerrainMerger;
import org.robustroute.terrain.TerrainParams;
import org.robustroute.terrain.TerrainPreprocessor;

/**
 * Preprocessing: OSM file, elevation raster, land classes from a raster or derived from OSM, grid spacing, area
 * and output file. Run imports the roads, merges the terrain grid and writes the graph in the background with
 * progress and cancel, then hands the output file to the caller (which opens it).
 */
public final class PreprocessWizard extends JDialog {
    private static final long serialVersionUID = 1L;

    private final transient ConfigSource config;
    private final transient Consumer<Request> onDone;
    private final JTextField osm = new JTextField(30);
    private final JTextField dem = new JTextField(30);
    private final JTextField classes = new JTextField(30);
    private final JRadioButton classRaster = new JRadioButton("Class raster", true);
    private final JRadioButton deriveClasses = new JRadioButton("Derive classes from OSM");
    private final JTextField spacing = new JTextField(6);
    private final JTextField bbox = new JTextField(30);
    private final JTextField output = new JTextField(30);
    private final JLabel error = new JLabel(" ");
    private final JTextArea summary = new JTextArea(5, 50);
    private final TaskPanel tasks = new TaskPanel();
    private final JButton run = new JButton("Run");
    private final JButton close = new JButton("Close");

    public PreprocessWizard(Window owner, ConfigSource config, Consumer<Request> onDone) {
        super(owner, "Preprocess OSM and terrain", ModalityType.MODELESS);
        this.config = config;
        this.onDone = onDone;
        setName("preprocessWizard");
        osm.setName("wizardOsm");
        dem.setName("wizardDem");
        classes.setName("wizardClasses");
        classRaster.setName("wizardClassRaster");
        deriveClasses.setName("wizardDeriveClasses");
        spacing.setName("wizardSpacing");
        bbox.setName("wizardBbox");
        output.setName("wizardOutput");
        error.setName("wizardError");
        summary.setName("wizardSummary");
        run.setName("wizardRun");
        close.setName("wizardClose");
        error.setForeground(new Color(0xB00020));
        summary.setEditable(false);
        spacing.setText(String.format(Locale.ROOT, "%.0f", TerrainParams.load(config).spacingM()));
        ButtonGroup g = new ButtonGroup();
        g.add(classRaster);
        g.add(deriveClasses);
        classRaster.addActionListener(e -> classes.setEnabled(true));
        deriveClasses.addActionListener(e -> classes.setEnabled(false));

        JPanel form = new JPanel(new GridBagLayout());
        form.setBorder(BorderFactory.createEmptyBorder(10, 10, 10, 10));
        int row = 0;
        row(form, row++, "1. OSM file (.osm, .osm.gz, .pbf)", osm, browse(osm, false));
        row(form, row++, "2. Elevation raster (optional)", dem, browse(dem, false));
        JPanel choice = new JPanel(new FlowLayout(FlowLayout.LEFT, 0, 0));
        choice.add(classRaster);
        choice.add(deriveClasses);
        row(form, row++, "3. Land classes", choice, null);
        row(form, row++, "    class raster (LAS codes)", classes, browse(classes, false));
        row(form, row++, "4. Grid spacing (m)", spacing, null);
        row(form, row++, "    area MINLON,MINLAT,MAXLON,MAXLAT (optional)", bbox, null);
        row(form, row++, "5. Output graph (.rrg)", output, browse(output, true));
        GridBagConstraints c = new GridBagConstraints();
        c.gridy = row++;
        c.gridwidth = 3;
        c.anchor = GridBagConstraints.WEST;
        form.add(error, c);
        c.gridy = row;
        c.fill = GridBagConstraints.BOTH;
        form.add(new javax.swing.JScrollPane(summary), c);

        run.addActionListener(e -> run());
        close.addActionListener(e -> dispose());
        JPanel south = new JPanel(new BorderLayout());
        south.add(tasks, BorderLayout.CENTER);
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        buttons.add(run);
        buttons.add(close);
        south.add(buttons, BorderLayout.EAST);
        getContentPane().add(form, BorderLayout.CENTER);
        getContentPane().add(south, BorderLayout.SOUTH);
        pack();
        setLocationRelativeTo(owner);
    }

    private static void row(JPanel form, int row, String label, java.awt.Component field, JButton button) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridy = row;
        c.insets = new Insets(3, 3, 3, 3);
        c.anchor = GridBagConstraints.WEST;
        form.add(new JLabel(label), c);
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        form.add(field, c);
        if (button != null) {
            c.weightx = 0;
            form.add(button, c);
        }
    }

    private JButton browse(JTextField target, boolean save) {
        JButton b = new JButton("...");
        b.addActionListener(e -> {
            JFileChooser fc = new JFileChooser(target.getText().isBlank() ? null
                    : Path.of(target.getText()).toAbsolutePath().getParent().toFile());
            int r = save ? fc.showSaveDialog(this) : fc.showOpenDialog(this);
            if (r == JFileChooser.APPROVE_OPTION) {
                target.setText(fc.getSelectedFile().getPath());
            }
        });
        return b;
    }

    /**
     * What the form asks for, checked.
     *
     * @param osm      the OSM file
     * @param dem      elevation rasters (empty for none)
     * @param classes  class rasters (empty: derived from the OSM file)
     * @param spacingM terrain grid spacing, metres
     * @param bbox     the area, or null for the whole OSM extent
     * @param output   the graph file written
     */
    public record Request(Path osm, List<Path> dem, List<Path> classes, double spacingM, BBox bbox, Path output) {
    }

    /**
     * @throws DataException naming the field and what to do
     */
    Request request() {
        Path o = existing(osm.getText(), "OSM file", true);
        Path d = existing(dem.getText(), "elevation raster", false);
        Path c = classRaster.isSelected() ? existing(classes.getText(), "class raster", true) : null;
        double sp;
        try {
            sp = Double.parseDouble(spacing.getText().trim());
        } catch (NumberFormatException e) {
            throw new DataException("grid spacing '" + spacing.getText() + "' is not a number: type metres, for "
                    + "example 20");
        }
        if (!(sp >= 1 && sp <= 1000)) {
            throw new DataException("grid spacing " + spacing.getText().trim() + " m is outside 1 .. 1000 m");
        }
        BBox b = null;
        if (!bbox.getText().isBlank()) {
            try {
                b = BBox.parse(bbox.getText().trim());
            } catch (IllegalArgumentException e) {
                throw new DataException("area: " + e.getMessage());
            }
        }
        String out = output.getText().trim();
        if (out.isEmpty()) {
            throw new DataException("choose the output graph file (.rrg)");
        }
        Path op = Path.of(out);
        if (op.toAbsolutePath().getParent() == null || !Files.isDirectory(op.toAbsolutePath().getParent())) {
            throw new DataException("the folder of the output file " + out + " does not exist: create it or pick "
                    + "another place");
        }
        return new Request(o, d == null ? List.of() : List.of(d), c == null ? List.of() : List.of(c), sp, b, op);
    }

    private static Path existing(String text, String what, boolean required) {
        String t = text.trim();
        if (t.isEmpty()) {
            if (required) {
                throw new DataException("choose the " + what);
            }
            return null;
        }
        Path p = Path.of(t);
        if (!Files.isRegularFile(p)) {
            throw new DataException("the " + what + " " + t + " does not exist: check the path or press ...");
        }
        return p;
    }

    private void run() {
        Request r;
        try {
            r = request();
            error.setText(" ");
        } catch (DataException e) {
            error.setText(e.getMessage());
            return;
        }
        run.setEnabled(false);
        summary.setText("");
        BackgroundTask.start("Preprocessing", p -> {
            p.update("importing roads from " + r.osm().getFileName(), -1, -1);
            Graph roads = OsmImporter.importFile(r.osm(), config, p).graph();
            p.checkCancelled();
            TerrainParams params = TerrainParams.load(config).withSpacing(r.spacingM()).withBbox(r.bbox());
            TerrainMerger.MergeResult m = TerrainPreprocessor.run(roads, r.osm(), r.dem(), r.classes(), params,
                    Double.NaN, config, p);
            p.checkCancelled();
            p.update("writing " + r.output().getFileName(), -1, -1);
            GraphFile.write(m.graph(), r.output(), p);
            return m.report().summary();
        }, text -> {
            summary.setText(text);
            summary.setCaretPosition(0);
            onDone.accept(r);
        }, () -> run.setEnabled(true), this, tasks);
    }

    /** @return the wizard's task strip (tests wait on it) */
    public TaskPanel taskPanel() {
        return tasks;
    }

    /** @return the validation message shown, blank when none */
    public String errorText() {
        return error.getText();
    }

    /** @return the summary of the last run */
    public String summaryText() {
        return summary.getText();
    }

    /** Fills the form (the demo and tests). */
    public void fill(Path osmFile, Path demFile, Path classFile, double spacingM, BBox area, Path out) {
        osm.setText(osmFile == null ? "" : osmFile.toString());
        dem.setText(demFile == null ? "" : demFile.toString());
        if (classFile == null) {
            deriveClasses.setSelected(true);
            classes.setEnabled(false);
        } else {
            classRaster.setSelected(true);
            classes.setText(classFile.toString());
        }
        spacing.setText(String.format(Locale.ROOT, "%s", spacingM));
        bbox.setText(area == null ? "" : area.toString());
        output.setText(out == null ? "" : out.toString());
    }
}
