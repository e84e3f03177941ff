package org.robustroute.graph.config;

import java.util.Collection;

/** Suggests the allowed key a misspelled one was meant to be. */
public final class Spelling {
    private Spelling() {
    }

    /**
     * @return the allowed key nearest to the given one by edit distance, when it is near enough to be a typo (at
     *         most a third of the key's letters, at least two, or the key is the allowed one without or with a
     *         unit suffix such as {@code _m}); null when none is
     */
    public static String nearest(String key, Collection<String> allowed) {
        String best = null;
        int bestD = Integer.MAX_VALUE;
        int limit = Math.max(2, key.length() / 3);
        for (String a : allowed) {
            int d = distance(key, a);
            boolean near = d <= limit || a.startsWith(key + "_") || key.startsWith(a + "_");
            if (near && d < bestD) {
                best = a;
                bestD = d;
            }
        }
        return best;
    }

    /** Levenshtein distance: the fewest inserted, deleted or replaced characters that turn a into b. */
    public static int distance(String a, String b) {
        int[] prev = new int[b.length() + 1];
        int[] cur = new int[b.length() + 1];
        for (int j = 0; j <= b.length(); j++) {
            prev[j] = j;
        }
        for (int i = 1; i <= a.length(); i++) {
            cur[0] = i;
            for (int j = 1; j <= b.length(); j++) {
                int sub = prev[j - 1] + (a.charAt(i - 1) == b.charAt(j - 1) ? 0 : 1);
                cur[j] = Math.min(sub, Math.min(prev[j] + 1, cur[j - 1] + 1));
            }
            int[] t = prev;
            prev = cur;
            cur = t;
        }
        return prev[b.length()];
    }
}
