package org.robustroute.app.gui;

import java.awt.Window;
import java.util.LinkedHashMap;
import java.util.Map;
import javax.swing.JComboBox;
import org.robustroute.robustness.sim.PenaltyModel;
import org.robustroute.robustness.sim.SimulationSettings;

/**
 * The roadblock simulation's settings for this session: equidistant points every so many metres, or a number of
 * random points from a seed; the block radius, the penalty model and the re-routability tolerance. Each field is
 * checked as it is typed and on OK, the problem written next to it (the ranges of {@link SimulationSettings}).
 */
final class SimulationDialog extends FieldDialog<SimulationSettings> {
    private static final long serialVersionUID = 1L;

    /** How a typed value changes the settings; throws for a value out of range. */
    @FunctionalInterface
    private interface Setter {
        SimulationSettings apply(SimulationSettings s, String text);
    }

    private final transient Map<String, Setter> setters = new LinkedHashMap<>();
    private final JComboBox<String> model = new JComboBox<>();
    private final transient SimulationSettings base;

    SimulationDialog(Window owner, SimulationSettings current) {
        super(owner, "Simulation settings", "simulation");
        this.base = current;
        field("spacing_m", "Spacing of blocks (m)", format(current.spacingM()),
                (s, t) -> s.withSpacing(number(t)).withRandom(s.randomPoints(), s.seed()));
        field("random_points", "Random blocks per route (0: equidistant)", String.valueOf(current.randomPoints()),
                (s, t) -> s.withRandom(whole(t), s.seed()));
        field("random_seed", "Seed of the random blocks", String.valueOf(current.seed()),
                (s, t) -> s.withRandom(s.randomPoints(), wholeLong(t)));
        field("radius_m", "Block radius (m)", format(current.radiusM()), (s, t) -> s.withRadius(number(t)));
        field("tolerance_min", "Re-routable within (min)", format(current.toleranceS() / 60),
                (s, t) -> s.withTolerance(number(t) * 60));
        for (PenaltyModel m : PenaltyModel.values()) {
            model.addItem(m.cliName());
        }
        model.setName("simulation.model");
        model.setSelectedItem(current.model().cliName());
        model.setToolTipText("discovered: the block is found on arrival at it; known: it is known before departure");
        addRow("Penalty model", model, null);
        finish(owner);
    }

    private void field(String key, String label, String value, Setter set) {
        setters.put(key, set);
        field(key, label, value);
    }

    private static double number(String t) {
        try {
            return Double.parseDouble(t.replace(',', '.'));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(t.isBlank() ? "enter a number" : "'" + t + "' is not a number");
        }
    }

    private static int whole(String t) {
        return (int) whole(t, Integer.MIN_VALUE, Integer.MAX_VALUE);
    }

    private static long wholeLong(String t) {
        return whole(t, Long.MIN_VALUE, Long.MAX_VALUE);
    }

    private static long whole(String t, long min, long max) {
        try {
            long v = Long.parseLong(t);
            if (v < min || v > max) {
                throw new NumberFormatException();
            }
            return v;
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(t.isBlank() ? "enter a whole number" : "'" + t
                    + "' is not a whole number");
        }
    }

    /** Checks the field against the settings shown first: "use a positive distance" and the like. */
    @Override
    protected String problem(String key, String text) {
        try {
            setters.get(key).apply(base, text);
            return null;
        } catch (IllegalArgumentException e) {
            String m = e.getMessage();
            int at = m.indexOf("is not allowed; ");
            return at >= 0 ? m.substring(at + "is not allowed; ".length()) : m;
        }
    }

    @Override
    protected SimulationSettings build() {
        SimulationSettings s = base;
        for (String k : keys()) {
            s = setters.get(k).apply(s, text(k));
        }
        return s.withModel(PenaltyModel.parse((String) model.getSelectedItem()));
    }
}
