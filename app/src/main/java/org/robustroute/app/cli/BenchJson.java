package org.robustroute.app.cli;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.io.StringWriter;
import java.io.UncheckedIOException;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;

/** One benchmark figure as a single JSON line: {@code {"bench":"routing","metric":"load_ms","value":12.3,...}}. */
public final class BenchJson {
    private static final JsonFactory JSON = new JsonFactory();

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

    /**
     * @return the line as JSON, written by Jackson's generator so that any string (quotes, tabs, newlines, control
     * characters) is escaped; doubles with four decimals, NaN and infinities as null
     */
    @Override
    public String toString() {
        StringWriter out = new StringWriter();
        try (JsonGenerator j = JSON.createGenerator(out)) {
            j.writeStartObject();
            for (Map.Entry<String, Object> e : fields.entrySet()) {
                j.writeFieldName(e.getKey());
                Object v = e.getValue();
                if (v instanceof Double || v instanceof Float) {
                    double d = ((Number) v).doubleValue();
                    if (Double.isFinite(d)) {
                        j.writeNumber(String.format(Locale.ROOT, "%.4f", d));
                    } else {
                        j.writeNull();
                    }
                } else if (v instanceof Integer || v instanceof Short || v instanceof Byte) {
                    j.writeNumber(((Number) v).intValue());
                } else if (v instanceof Long l) {
                    j.writeNumber(l);
                } else if (v instanceof Number n) {
                    j.writeNumber(n.toString());
                } else if (v instanceof Boolean b) {
                    j.writeBoolean(b);
                } else if (v == null) {
                    j.writeNull();
                } else {
                    j.writeString(v.toString());
                }
            }
            j.writeEndObject();
        } catch (IOException e) {
            throw new UncheckedIOException(e);          // a StringWriter does not fail
        }
        return out.toString();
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
