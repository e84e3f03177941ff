package org.robustroute.graph.config;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.DataException;

/** The one config reader: every malformed document is refused with one line naming file, line and field. */
class ConfigNodeTest {
    private static final String F = "cfg/routing.yaml";

    private static ConfigNode parse(String yaml) {
        return parse(yaml.getBytes(StandardCharsets.UTF_8));
    }

    private static ConfigNode parse(byte[] bytes) {
        return ConfigNode.parse(new ByteArrayInputStream(bytes), F);
    }

    private static String refusal(String yaml) {
        Throwable t = org.assertj.core.api.Assertions.catchThrowable(() -> parse(yaml));
        assertThat(t).isInstanceOf(DataException.class);
        assertThat(t.getMessage()).doesNotContain("\n").doesNotContain("Source:");
        return t.getMessage();
    }

    @Test
    void misspelledKeyNamesItsLineAndTheNearestAllowedKey() {
        ConfigNode n = parse("# routing\nalgorithm: astar\n\ntop_sped_kmh: 90\n");
        assertThatThrownBy(() -> n.allowOnly("algorithm", "top_speed_kmh", "offroad_speed_kmh"))
                .isInstanceOf(DataException.class)
                .hasMessage(F + ": unknown field 'top_sped_kmh' at line 4; did you mean top_speed_kmh? Allowed fields"
                        + " here: algorithm, top_speed_kmh, offroad_speed_kmh");
    }

    @Test
    void keyWithoutItsUnitSuffixIsSuggestedTheSuffixedOne() {
        ConfigNode n = parse("spacing: 50\n");
        assertThatThrownBy(() -> n.allowOnly("spacing_m", "radius_m"))
                .hasMessage(F + ": unknown field 'spacing' at line 1; did you mean spacing_m? Allowed fields here:"
                        + " spacing_m, radius_m");
    }

    @Test
    void unrelatedKeyListsTheAllowedOnesWithoutAGuess() {
        ConfigNode n = parse("a: 1\nb:\n  colour: red\n");
        assertThatThrownBy(() -> n.child("b").allowOnly("size_m", "mass_kg"))
                .hasMessage(F + ": unknown field 'b.colour' at line 3; allowed fields here: size_m, mass_kg");
    }

    @Test
    void unknownKeyInAListOfMappingsNamesItsIndexAndLine() {
        ConfigNode n = parse("steps:\n  - class: 3\n  - class: 4\n    geomtry: area\n");
        List<ConfigNode> steps = n.children("steps");
        steps.get(0).allowOnly("class", "geometry");
        assertThatThrownBy(() -> steps.get(1).allowOnly("class", "geometry"))
                .hasMessage(F + ": unknown field 'steps[1].geomtry' at line 4; did you mean geometry? Allowed fields"
                        + " here: class, geometry");
    }

    @Test
    void duplicateKeyNamesBothLines() {
        assertThat(refusal("a: 1\nb: 2\na: 3\n"))
                .isEqualTo(F + ": duplicate field 'a' at line 3 (first given at line 1); give each field once");
        assertThat(refusal("x:\n  y: 1\n  z: 2\n  y: 3\n"))
                .isEqualTo(F + ": duplicate field 'x.y' at line 4 (first given at line 2); give each field once");
    }

    @Test
    void sameKeyInTwoMappingsIsNoDuplicate() {
        ConfigNode n = parse("a:\n  v: 1\nb:\n  v: 2\n");
        assertThat(n.child("b").number("v", 0, 5, "")).isEqualTo(2);
        assertThat(n.child("b").line("v")).isEqualTo(4);
    }

    @Test
    void syntaxErrorIsOneLineWithLineAndColumn() {
        assertThat(refusal("highways:\n  primary: { speed_kmh: 50\n  secondary: [\n"))
                .isEqualTo(F + ": not valid YAML at line 3, column 12: while parsing a flow mapping, expected ',' or"
                        + " '}', but got :");
        assertThat(refusal("a: b: c\n"))
                .isEqualTo(F + ": not valid YAML at line 1, column 5: mapping values are not allowed here");
    }

    @Test
    void tabIndentationIsASyntaxErrorAtItsLine() {
        assertThat(refusal("a: 1\n\tb: 2\n")).startsWith(F + ": not valid YAML at line 2, column 1: ")
                .contains("found character '\\t(TAB)' that cannot start any token");
    }

    @Test
    void nanAndInfinityAreRefusedNamingTheField() {
        assertThat(refusal("top_speed_kmh: .nan\n"))
                .isEqualTo(F + ": field 'top_speed_kmh' at line 1 is .nan, not a finite number; give a number");
        assertThat(refusal("a: 1\nlimits:\n  - 5\n  - -.inf\n"))
                .isEqualTo(F + ": field 'limits[1]' at line 4 is -.inf, not a finite number; give a number");
    }

    @Test
    void numberBeyondDoubleIsRefusedAsNotFinite() {
        ConfigNode n = parse("top_speed_kmh: 1e999\n");
        assertThatThrownBy(() -> n.number("top_speed_kmh", 1, 300, "km/h"))
                .hasMessage(F + ": field 'top_speed_kmh' is Infinity, not a finite number (1 .. 300 km/h)");
    }

    @Test
    void hugeFiniteNumberIsOutsideTheNamedRange() {
        ConfigNode n = parse("top_speed_kmh: 1e308\n");
        assertThatThrownBy(() -> n.number("top_speed_kmh", 1, 300, "km/h"))
                .hasMessage(F + ": field 'top_speed_kmh' is 1.0E308, outside the allowed range 1 .. 300 km/h");
    }

    @Test
    void binaryFileIsRefusedInOneLine() {
        byte[] png = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13};
        assertThatThrownBy(() -> parse(png)).isInstanceOf(DataException.class)
                .hasMessage(F + ": is a binary file (byte 0x00 at offset 8), not YAML text; give a UTF-8 YAML config"
                        + " file");
    }

    @Test
    void latin1FileIsRefusedNamingTheByteAndLine() {
        byte[] latin1 = "name: M\u00fcnchen\n".getBytes(StandardCharsets.ISO_8859_1);
        assertThatThrownBy(() -> parse(("a: 1\n" + new String(latin1, StandardCharsets.ISO_8859_1))
                .getBytes(StandardCharsets.ISO_8859_1)))
                .hasMessage(F + ": is not UTF-8 text (byte 0xFC at line 2, offset 12); save it as UTF-8");
    }

    @Test
    void byteOrderMarkIsAccepted() {
        byte[] bom = {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF, 'a', ':', ' ', '7', '\n'};
        assertThat(parse(bom).number("a", 0, 10, "")).isEqualTo(7);
    }

    @Test
    void emptyFileAndListAtTheTopAreNoSettings() {
        assertThat(refusal("")).isEqualTo(F + ": expected a YAML mapping of settings at the top level");
        assertThat(refusal("- 1\n- 2\n")).isEqualTo(F + ": expected a YAML mapping of settings at the top level");
    }

    @Test
    void flagsListsAndRangesGiveTheirValueOrANamedRefusal() {
        ConfigNode n = parse("merge: true\nname: 5\ncodes: [1, 2, 300]\nfrac: [1.5]\ntags: [a, b]\nnested: [[1]]\n");
        assertThat(n.flag("merge")).isTrue();
        assertThat(n.flag("absent", false)).isFalse();
        assertThatThrownBy(() -> n.flag("name")).hasMessage(F + ": field 'name' must be true or false, got '5'");
        assertThatThrownBy(() -> n.flag("absent")).hasMessage(F + ": missing field 'absent' (true or false)");
        assertThatThrownBy(() -> n.integers("codes", 0, 255, ""))
                .hasMessage(F + ": field 'codes[2]' is 300, outside the allowed range 0 .. 255");
        assertThatThrownBy(() -> n.integers("frac", 0, 255, ""))
                .hasMessage(F + ": field 'frac[0]' must be a whole number (0 .. 255), got 1.5");
        assertThat(n.texts("tags")).containsExactly("a", "b");
        assertThatThrownBy(() -> n.texts("nested"))
                .hasMessage(F + ": field 'nested[0]' must be a single value, not a list or mapping");
        assertThatThrownBy(() -> n.children("tags")).hasMessage(F + ": field 'tags[0]' must be a mapping of settings");
    }

    @Test
    void spellingDistanceCountsEdits() {
        assertThat(Spelling.distance("top_sped_kmh", "top_speed_kmh")).isEqualTo(1);
        assertThat(Spelling.distance("kitten", "sitting")).isEqualTo(3);
        assertThat(Spelling.distance("", "abc")).isEqualTo(3);
        assertThat(Spelling.nearest("colour", List.of("size_m", "mass_kg"))).isNull();
        assertThat(Spelling.nearest("max_strech", List.of("max_share", "max_stretch"))).isEqualTo("max_stretch");
    }
}
