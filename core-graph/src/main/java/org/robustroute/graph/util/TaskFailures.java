package org.robustroute.graph.util;

import java.util.concurrent.ExecutionException;

/** What a failed background task threw, thrown again on the thread that waited for it. */
public final class TaskFailures {
    private TaskFailures() {
    }

    /**
     * @param e the failure of a task
     * @return the task's unchecked exception itself (so that a {@code DataException} keeps its message), for the
     * caller to throw; any other cause wrapped in an {@link IllegalStateException}
     * @throws Error when the task failed with one (an out-of-memory error stays what it is)
     */
    public static RuntimeException unwrap(ExecutionException e) {
        Throwable c = e.getCause();
        if (c instanceof Error err) {
            throw err;
        }
        return c instanceof RuntimeException re ? re : new IllegalStateException(c);
    }
}
