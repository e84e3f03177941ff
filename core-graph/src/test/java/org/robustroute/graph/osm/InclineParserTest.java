package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class InclineParserTest {
    ImportWarnings warnings = new ImportWarnings();
    InclineParser parser = new InclineParser(warnings);

    double parse(String v) {
        return parser.parse(v, 42);
    }

    @Test
    void percentagesAreRiseOverRunAlongTheWay() {
        assertThat(parse("12%")).isCloseTo(0.12, within(1e-12));
        assertThat(parse("-8%")).isCloseTo(-0.08, within(1e-12));
        assertThat(parse(" +5 % ")).isCloseTo(0.05, within(1e-12));
        assertThat(parse("7,5%")).isCloseTo(0.075, within(1e-12));
        assertThat(parse("10")).as("a bare number is percent").isCloseTo(0.10, within(1e-12));
        assertThat(warnings.count()).isZero();
    }

    @Test
    void degreesAreConvertedToRiseOverRun() {
        assertThat(parse("5°")).isCloseTo(Math.tan(Math.toRadians(5)), within(1e-12));
        assertThat(parse("-3 deg")).isCloseTo(-Math.tan(Math.toRadians(3)), within(1e-12));
        assertThat(parse("45°")).isCloseTo(1.0, within(1e-12));
        assertThat(warnings.count()).isZero();
    }

    @Test
    void aDirectionWithoutASizeLeavesTheDemGradeWithoutAWarning() {
        assertThat(parse("up")).isNaN();
        assertThat(parse("Down")).isNaN();
        assertThat(parse("yes")).isNaN();
        assertThat(parse(null)).isNaN();
        assertThat(warnings.count()).isZero();
    }

    @Test
    void unreadableOrImplausibleValuesAreCountedWarningsNamingWayAndValue() {
        assertThat(parse("steep")).isNaN();
        assertThat(parse("150%")).isNaN();
        assertThat(parse("60°")).isNaN();
        assertThat(warnings.count()).isEqualTo(3);
        assertThat(warnings.first().get(0)).isEqualTo("way 42: cannot read incline='steep' (expected a percentage"
                + " such as 12% or -8%, an angle such as 5°, up or down); the grade from the DEM is used instead");
        assertThat(warnings.first().get(1)).contains("incline='150%'").contains("steeper than 100 %");
    }
}
