package org.robustroute.app.gui;

import java.awt.Component;
import java.util.logging.Level;
import java.util.logging.Logger;
import javax.swing.JOptionPane;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Progress;

/** Shows errors in a dialog that says what went wrong and what to do, and logs them. */
public final class ErrorDialogs {
    private static final Logger LOG = Logger.getLogger(ErrorDialogs.class.getName());

    private ErrorDialogs() {
    }

    /**
     * Shows the error. User errors ({@link DataException}, {@link IllegalArgumentException}) show their message,
     * which names the file or value and the fix; anything else is reported as an internal error with the advice to
     * look at the log.
     *
     * @param what what the user was doing, for example "Opening the graph file"
     */
    public static void show(Component parent, String what, Throwable error) {
        Throwable t = unwrap(error);
        String text;
        if (t instanceof Progress.CancelledException) {
            LOG.info(what + ": cancelled");
            return;
        }
        if (t instanceof DataException || t instanceof IllegalArgumentException) {
            LOG.log(Level.WARNING, what + " failed: " + t.getMessage());
            text = what + " failed:\n" + t.getMessage();
        } else {
            LOG.log(Level.SEVERE, what + " failed with an internal error", t);
            text = what + " failed with an internal error:\n" + t
                    + "\n\nThis is a bug. The details are in the log; please report them with the steps you took.";
        }
        JOptionPane.showMessageDialog(parent, wrap(text), "RobustRoute: " + what, JOptionPane.ERROR_MESSAGE);
    }

    /** Shows a problem the user can fix, without a stack trace. */
    public static void advise(Component parent, String title, String message) {
        LOG.info(title + ": " + message);
        JOptionPane.showMessageDialog(parent, wrap(message), "RobustRoute: " + title, JOptionPane.WARNING_MESSAGE);
    }

    static Throwable unwrap(Throwable t) {
        while ((t instanceof java.util.concurrent.ExecutionException
                || t instanceof java.lang.reflect.InvocationTargetException
                || t instanceof java.util.concurrent.CompletionException) && t.getCause() != null) {
            t = t.getCause();
        }
        return t;
    }

    private static String wrap(String s) {
        StringBuilder out = new StringBuilder();
        for (String line : s.split("\n", -1)) {
            int col = 0;
            for (String word : line.split(" ")) {
                if (col > 0 && col + word.length() > 90) {
                    out.append('\n');
                    col = 0;
                } else if (col > 0) {
                    out.append(' ');
                    col++;
                }
                out.append(word);
                col += word.length();
            }
            out.append('\n');
        }
        return out.toString().trim();
    }
}
