package org.robustroute.graph.rules;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * The table of road rules an edge may carry: limits, access tags, barriers and turn bans. Each edge holds one rule
 * id ({@link org.robustroute.graph.Graph#ruleId(int)}; 0 is the empty rule most edges share), and a rule is a short
 * list of items. Identical rules are stored once, so the table grows with the number of distinct tag combinations,
 * not with the number of edges.
 * <p>
 * An item is {@code (type, key, value, condition, condition value, ref)}:
 * <ul>
 * <li>{@link #LIMIT}: key = {@link LimitKind} ordinal, value in its unit; {@link #LIMIT_BELOW}: a clearance known
 * only to be below {@code value} metres; {@link #LIMIT_UNREAD}: a limit tag of kind {@code key} that could not be
 * read (the route output warns).</li>
 * <li>{@link #ACCESS}: key = string id of the access tag ({@code hgv}), value = {@link AccessValue} ordinal.</li>
 * <li>{@link #BARRIER}: key = string id of the barrier type, ref = OSM node id; followed by its
 * {@link #BARRIER_ACCESS} items.</li>
 * <li>{@link #TURN}: the edge is the last of a banned turn; key = string id of the restriction type, ref = OSM
 * relation id; followed by {@link #TURN_FOR} (the category of {@code restriction:CAT}) and {@link #TURN_EXCEPT}
 * items (categories of {@code except=*}).</li>
 * </ul>
 * A condition ({@link Condition}) makes an item apply only to vehicles above or below a size, as in
 * {@code hgv:conditional=no @ (weight>7.5)}. Immutable.
 */
public final class RoadRules {
    public static final byte LIMIT = 1;
    public static final byte LIMIT_BELOW = 2;
    public static final byte LIMIT_UNREAD = 3;
    public static final byte ACCESS = 4;
    public static final byte BARRIER = 5;
    public static final byte BARRIER_ACCESS = 6;
    public static final byte TURN = 7;
    public static final byte TURN_FOR = 8;
    public static final byte TURN_EXCEPT = 9;

    /** The empty table: one rule (id 0) without items. */
    public static final RoadRules EMPTY = new Builder().build();

    final int[] ruleStart;
    final byte[] type;
    final int[] key;
    final float[] value;
    final byte[] cond;
    final float[] condValue;
    final long[] ref;
    final String[] strings;

    /** Arrays as stored in the graph file; see the class comment for their meaning. */
    public RoadRules(int[] ruleStart, byte[] type, int[] key, float[] value, byte[] cond, float[] condValue,
                     long[] ref, String[] strings) {
        int items = type.length;
        if (ruleStart.length < 2 || ruleStart[0] != 0 || ruleStart[ruleStart.length - 1] != items
                || key.length != items || value.length != items || cond.length != items
                || condValue.length != items || ref.length != items) {
            throw new IllegalArgumentException("rule table arrays disagree in length");
        }
        this.ruleStart = ruleStart;
        this.type = type;
        this.key = key;
        this.value = value;
        this.cond = cond;
        this.condValue = condValue;
        this.ref = ref;
        this.strings = strings;
    }

    /** @return number of rules, the empty rule 0 included */
    public int ruleCount() {
        return ruleStart.length - 1;
    }

    /** @return the first item of the rule */
    public int itemsFrom(int rule) {
        return ruleStart[rule];
    }

    /** @return one past the last item of the rule */
    public int itemsEnd(int rule) {
        return ruleStart[rule + 1];
    }

    /** @return number of items over all rules */
    public int itemCount() {
        return type.length;
    }

    public byte type(int item) {
        return type[item];
    }

    public int key(int item) {
        return key[item];
    }

    public float value(int item) {
        return value[item];
    }

    /** @return the condition code of the item ({@link Condition#NONE} when it always applies) */
    public byte condition(int item) {
        return cond[item];
    }

    /** @return the threshold of the item's condition, tonnes or metres */
    public float conditionValue(int item) {
        return condValue[item];
    }

    /** @return the OSM node id of a barrier, the relation id of a turn ban, else 0 */
    public long ref(int item) {
        return ref[item];
    }

    /** @return the string with the given id (a tag, barrier type or restriction type) */
    public String string(int id) {
        return strings[id];
    }

    /** @return number of strings */
    public int stringCount() {
        return strings.length;
    }

    /** @return the id of the string, or -1 when the table does not hold it */
    public int stringId(String s) {
        for (int i = 0; i < strings.length; i++) {
            if (strings[i].equals(s)) {
                return i;
            }
        }
        return -1;
    }

    // raw arrays for the graph file
    public int[] ruleStartArray() {
        return ruleStart;
    }

    public byte[] typeArray() {
        return type;
    }

    public int[] keyArray() {
        return key;
    }

    public float[] valueArray() {
        return value;
    }

    public byte[] conditionArray() {
        return cond;
    }

    public float[] conditionValueArray() {
        return condValue;
    }

    public long[] refArray() {
        return ref;
    }

    public String[] stringArray() {
        return strings;
    }

    /** One item while a rule is assembled. */
    public record Item(byte type, int key, float value, byte cond, float condValue, long ref) {
        /** @return an item that always applies */
        public static Item of(byte type, int key, float value, long ref) {
            return new Item(type, key, value, Condition.NONE, Float.NaN, ref);
        }
    }

    /** Collects rules, storing each distinct one once. Rule 0 is the empty rule. */
    public static final class Builder {
        private final List<Item> items = new ArrayList<>();
        private final List<Integer> starts = new ArrayList<>(List.of(0, 0));
        private final Map<List<Item>, Integer> index = new HashMap<>();
        private final List<String> strings = new ArrayList<>();
        private final Map<String, Integer> stringIds = new HashMap<>();

        public Builder() {
            index.put(List.of(), 0);
        }

        /** Starts from a copy of an existing table, rule and string ids unchanged. */
        public Builder(RoadRules from) {
            this();
            for (String s : from.strings) {
                string(s);
            }
            for (int r = 1; r < from.ruleCount(); r++) {
                intern(from.items(r));
            }
        }

        /** @return the id of the string, added when new */
        public int string(String s) {
            return stringIds.computeIfAbsent(s, k -> {
                strings.add(k);
                return strings.size() - 1;
            });
        }

        /** @return the id of the rule with exactly these items (in this order), added when new */
        public int intern(List<Item> rule) {
            Integer id = index.get(rule);
            if (id != null) {
                return id;
            }
            List<Item> copy = List.copyOf(rule);
            items.addAll(copy);
            starts.add(items.size());
            int newId = starts.size() - 2;
            index.put(copy, newId);
            return newId;
        }

        /** @return the items of a rule built so far */
        public List<Item> items(int rule) {
            return new ArrayList<>(items.subList(starts.get(rule), starts.get(rule + 1)));
        }

        /** @return number of rules so far, the empty rule included */
        public int ruleCount() {
            return starts.size() - 1;
        }

        public RoadRules build() {
            int n = items.size();
            byte[] t = new byte[n];
            int[] k = new int[n];
            float[] v = new float[n];
            byte[] c = new byte[n];
            float[] cv = new float[n];
            long[] r = new long[n];
            for (int i = 0; i < n; i++) {
                Item it = items.get(i);
                t[i] = it.type();
                k[i] = it.key();
                v[i] = it.value();
                c[i] = it.cond();
                cv[i] = it.condValue();
                r[i] = it.ref();
            }
            int[] s = starts.stream().mapToInt(Integer::intValue).toArray();
            return new RoadRules(s, t, k, v, c, cv, r, strings.toArray(new String[0]));
        }
    }

    /** @return the items of a rule, as a list */
    public List<Item> items(int rule) {
        List<Item> out = new ArrayList<>();
        for (int i = ruleStart[rule]; i < ruleStart[rule + 1]; i++) {
            out.add(new Item(type[i], key[i], value[i], cond[i], condValue[i], ref[i]));
        }
        return out;
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof RoadRules)) {
            return false;
        }
        RoadRules x = (RoadRules) o;
        return Arrays.equals(ruleStart, x.ruleStart) && Arrays.equals(type, x.type) && Arrays.equals(key, x.key)
                && Arrays.equals(value, x.value) && Arrays.equals(cond, x.cond)
                && Arrays.equals(condValue, x.condValue) && Arrays.equals(ref, x.ref)
                && Arrays.equals(strings, x.strings);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(ruleStart) * 31 + Arrays.hashCode(type);
    }
}
