package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class TaskPanelTest {
    @Test
    void durationsAreMinutesAndSecondsOrHours() {
        assertThat(TaskPanel.formatDuration(0)).isEqualTo("0:00");
        assertThat(TaskPanel.formatDuration(61.4)).isEqualTo("1:01");
        assertThat(TaskPanel.formatDuration(3725)).isEqualTo("1:02:05");
        assertThat(TaskPanel.formatDuration(-3)).isEqualTo("0:00");
    }
}
