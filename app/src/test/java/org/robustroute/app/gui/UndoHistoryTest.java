package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.robustness.Conditions;

/** Undo and redo of routes, conditions and end points, without a window. */
class UndoHistoryTest {
    private final PlanningModel model = new PlanningModel();
    private final UndoHistory history = new UndoHistory(model);
    private final Conditions dry = Conditions.load(GuiTestSupport.config(), null, null, null);
    private final Conditions wet = dry.withWeather(dry.weather().withRain(30));
    private Conditions inForce = dry;
    private final List<Conditions> putBack = new ArrayList<>();

    UndoHistoryTest() {
        history.bindConditions(() -> inForce, c -> {
            inForce = c;
            putBack.add(c);
        });
    }

    private static List<PlannedRoute> routes(String... labels) {
        List<PlannedRoute> out = new ArrayList<>();
        for (String l : labels) {
            out.add(new PlannedRoute(l, Color.BLUE, List.of(new LatLon(50, 11), new LatLon(50.01, 11.01)), null,
                    null, null, false));
        }
        return List.copyOf(out);
    }

    @Test
    void endPointsAreUndoneAndRedoneOneAtATime() {
        LatLon a = new LatLon(50, 11);
        LatLon b = new LatLon(50.02, 11.03);
        history.step(() -> model.setStart(a));
        history.step(() -> model.setDestination(b));
        assertThat(history.undo()).isTrue();
        assertThat(model.destination()).isNull();
        assertThat(model.start()).isEqualTo(a);
        assertThat(history.undo()).isTrue();
        assertThat(model.start()).isNull();
        assertThat(history.undo()).isFalse();
        assertThat(history.redo()).isTrue();
        assertThat(history.redo()).isTrue();
        assertThat(model.destination()).isEqualTo(b);
        assertThat(history.redo()).isFalse();
    }

    @Test
    void undoingNewConditionsPutsTheOldOnesBackWithTheRoutesAsTheyWere() {
        model.setRoutes(routes("A", "B"));
        List<PlannedRoute> dryRoutes = model.routes();
        List<PlannedRoute> stale = routes("A", "B");
        history.step(() -> {
            inForce = wet;
            model.setRoutes(stale);  // marked stale at once, re-planned in the background
        });
        List<PlannedRoute> replanned = routes("A", "B");
        model.setRoutes(replanned);
        history.replaced(stale, model.routes());
        assertThat(history.undo()).isTrue();
        assertThat(inForce).isSameAs(dry);
        assertThat(putBack).containsExactly(dry);
        assertThat(model.routes()).isSameAs(dryRoutes);
        assertThat(history.redo()).isTrue();
        assertThat(inForce).isSameAs(wet);
        assertThat(model.routes()).as("the re-planned routes, not the stale ones").isSameAs(replanned);
    }

    @Test
    void aReplanFinishingAfterTheUndoGoesToTheRedoStep() {
        model.setRoutes(routes("A"));
        List<PlannedRoute> stale = routes("A");
        history.step(() -> {
            inForce = wet;
            model.setRoutes(stale);
        });
        assertThat(history.undo()).isTrue();
        List<PlannedRoute> replanned = routes("A");
        history.replaced(stale, replanned);  // the result arrived, but the model no longer shows its routes
        assertThat(history.redo()).isTrue();
        assertThat(model.routes()).isSameAs(replanned);
    }

    @Test
    void aChangeThatIsNoStepDropsTheOlderSteps() {
        history.step(() -> model.setStart(new LatLon(50, 11)));
        model.setRoutes(routes("A", "B", "C"));  // Generate: not a step
        assertThat(history.canUndo()).isFalse();
        assertThat(history.undo()).isFalse();
        assertThat(model.routes()).hasSize(3);
        assertThat(model.start()).isEqualTo(new LatLon(50, 11));
        history.step(() -> model.setRoutes(routes("A")));
        assertThat(history.undo()).isTrue();
        assertThat(model.routes()).hasSize(3);
        assertThat(history.undo()).as("the step before Generate is gone").isFalse();
    }

    @Test
    void aStepThatChangesNothingIsNoStep() {
        LatLon a = new LatLon(50, 11);
        history.step(() -> model.setStart(a));
        history.step(() -> model.setStart(new LatLon(50, 11)));
        assertThat(history.undo()).isTrue();
        assertThat(model.start()).isNull();
    }
}
