package org.robustroute.graph;

/**
 * Receives progress of long work (imports, preprocessing, simulations) and may ask it to stop. Implementations
 * must be thread-safe: work running on a pool reports from several threads.
 */
public interface Progress {
    /** A listener that ignores everything and never cancels. */
    Progress NONE = new Progress() {
        @Override
        public void update(String stage, long done, long total) {
        }
    };

    /**
     * @param stage what is being done, for example "reading ways"
     * @param done  units done so far
     * @param total units in all, or -1 when unknown
     */
    void update(String stage, long done, long total);

    /** @return true when the user asked to stop; work checks it regularly and throws {@link CancelledException} */
    default boolean isCancelled() {
        return false;
    }

    /** Throws {@link CancelledException} when cancelled. */
    default void checkCancelled() {
        if (isCancelled()) {
            throw new CancelledException();
        }
    }

    /** Thrown by work that stopped because its {@link Progress} was cancelled. */
    final class CancelledException extends RuntimeException {
        private static final long serialVersionUID = 1L;

        public CancelledException() {
            super("cancelled by the user");
        }
    }
}
