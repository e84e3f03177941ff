package org.robustroute.app.cli;

import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;

/** One benchmark figure as a single JSON line: {@code {"bench":"routing","metric":"load_ms","value":12.3,...}}. */
public final class BenchJson {
    private final Map<String, Object> fields = new LinkedHashMap<>();

    private BenchJson(String bench, String metric) {
        fields.put("bench", bench);
        fields.put("metric", metric);
    }

    /** @return a new line for the benchmark and metric */
    public static BenchJson of(String bench, String metric) {
        return new BenchJson(bench, metric);
    }

    /** Adds a field; numbers are written as numbers, anything else as a string. */
    public BenchJson with(String key, Object value) {
        fields.put(key, value);
        return this;
    }

    /** Prints the line to standard output. */
    public void print() {
        System.out.println(this);
    }

    @Override
    public String toString() {
        StringBuilder sb = new StringBuilder("{");
        boolean first = true;
        for (Map.Entry<String, Object> e : fields.entrySet()) {
            if (!first) {
                sb.append(',');
            }
            first = false;
            sb.append('"').append(escape(e.getKey())).append("\":");
            Object v = e.getValue();
            if (v instanceof Double d) {
                sb.append(Double.isFinite(d) ? String.format(Locale.ROOT, "%.4f", d) : "null");
            } else if (v instanceof Float f) {
                sb.append(Float.isFinite(f) ? String.format(Locale.ROOT, "%.4f", f) : "null");
            } else if (v instanceof Number || v instanceof Boolean) {
                sb.append(v);
            } else if (v == null) {
                sb.append("null");
            } else {
                sb.append('"').append(escape(v.toString())).append('"');
            }
        }
        return sb.append('}').toString();
    }

    private static String escape(String s) {
        return s.replace("\\", "\\\\").replace("\"", "\\\"");
    }

    /** @return the value at quantile q (0..1) of the values, sorting a copy */
    public static double quantile(double[] values, double q) {
        if (values.length == 0) {
            return Double.NaN;
        }
        double[] v = values.clone();
        java.util.Arrays.sort(v);
        int i = (int) Math.ceil(q * v.length) - 1;
        return v[Math.max(0, Math.min(v.length - 1, i))];
    }
}
