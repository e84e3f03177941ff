package org.robustroute.graph;

/**
 * Bad input: a file, value or setting that cannot be used. The message is for the user and names the file, the
 * position or field, and what to do; the command line prints it without a stack trace.
 */
public class DataException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public DataException(String message) {
        super(message);
    }

    public DataException(String message, Throwable cause) {
        super(message, cause);
    }
}
