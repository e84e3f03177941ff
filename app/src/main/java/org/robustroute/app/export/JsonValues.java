package org.robustroute.app.export;

import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.util.Map;

/** Writes plain Java values (the figures callers attach to routes) as JSON without an object mapper. */
final class JsonValues {
    private JsonValues() {
    }

    /**
     * Writes numbers (NaN and infinities as null), strings, booleans, null, maps with string keys, iterables,
     * primitive number arrays and object arrays; anything else as its {@code toString()}.
     */
    static void write(JsonGenerator j, Object v) throws IOException {
        if (v == null) {
            j.writeNull();
        } else if (v instanceof Double || v instanceof Float) {
            double d = ((Number) v).doubleValue();
            if (Double.isFinite(d)) {
                if (v instanceof Float) {
                    j.writeNumber((Float) v);
                } else {
                    j.writeNumber(d);
                }
            } else {
                j.writeNull();
            }
        } else if (v instanceof Integer || v instanceof Short || v instanceof Byte) {
            j.writeNumber(((Number) v).intValue());
        } else if (v instanceof Long) {
            j.writeNumber((Long) v);
        } else if (v instanceof java.math.BigDecimal b) {
            j.writeNumber(b);
        } else if (v instanceof java.math.BigInteger b) {
            j.writeNumber(b);
        } else if (v instanceof Number n) {
            write(j, n.doubleValue());
        } else if (v instanceof Boolean b) {
            j.writeBoolean(b);
        } else if (v instanceof CharSequence || v instanceof Enum<?>) {
            j.writeString(v.toString());
        } else if (v instanceof Map<?, ?> m) {
            j.writeStartObject();
            for (Map.Entry<?, ?> e : m.entrySet()) {
                j.writeFieldName(String.valueOf(e.getKey()));
                write(j, e.getValue());
            }
            j.writeEndObject();
        } else if (v instanceof Iterable<?> it) {
            j.writeStartArray();
            for (Object o : it) {
                write(j, o);
            }
            j.writeEndArray();
        } else if (v instanceof double[] a) {
            j.writeStartArray();
            for (double d : a) {
                write(j, d);
            }
            j.writeEndArray();
        } else if (v instanceof int[] a) {
            j.writeArray(a, 0, a.length);
        } else if (v instanceof long[] a) {
            j.writeArray(a, 0, a.length);
        } else if (v instanceof Object[] a) {
            j.writeStartArray();
            for (Object o : a) {
                write(j, o);
            }
            j.writeEndArray();
        } else {
            j.writeString(v.toString());
        }
    }
}
