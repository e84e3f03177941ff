package org.robustroute.graph.util;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.util.concurrent.ExecutionException;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.DataException;

class TaskFailuresTest {
    @Test
    void anUncheckedFailureOfTheTaskIsGivenBackItselfWithItsMessage() {
        DataException d = new DataException("dem.tif: block 3 is damaged; rebuild the file");
        assertThat(TaskFailures.unwrap(new ExecutionException(d))).isSameAs(d);
    }

    @Test
    void aCheckedFailureIsWrappedWithItsCause() {
        IOException io = new IOException("disk full");
        RuntimeException r = TaskFailures.unwrap(new ExecutionException(io));
        assertThat(r).isInstanceOf(IllegalStateException.class).hasCause(io);
    }

    @Test
    void anErrorOfTheTaskIsThrownAsItIs() {
        OutOfMemoryError oom = new OutOfMemoryError("Java heap space");
        assertThatThrownBy(() -> TaskFailures.unwrap(new ExecutionException(oom))).isSameAs(oom);
    }
}
