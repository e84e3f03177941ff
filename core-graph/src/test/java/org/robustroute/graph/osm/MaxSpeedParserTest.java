package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class MaxSpeedParserTest {
    ImportWarnings warnings = new ImportWarnings();
    MaxSpeedParser parser = new MaxSpeedParser(RoadConfig.load(), warnings);

    double parse(String v) {
        return parser.parse(v, 42, "maxspeed");
    }

    @Test
    void plainNumbersAreKmh() {
        assertThat(parse("50")).isEqualTo(50.0);
        assertThat(parse(" 100 ")).isEqualTo(100.0);
        assertThat(parse("7.5")).isEqualTo(7.5);
        assertThat(parse("30 km/h")).isEqualTo(30.0);
        assertThat(parse("30kmh")).isEqualTo(30.0);
        assertThat(warnings.count()).isZero();
    }

    @Test
    void milesAndKnotsAreConverted() {
        assertThat(parse("50 mph")).isCloseTo(80.467, within(1e-3));
        assertThat(parse("30mph")).isCloseTo(48.280, within(1e-3));
        assertThat(parse("10 knots")).isCloseTo(18.52, within(1e-9));
    }

    @Test
    void wordsAndCodesUseTheConfiguredSpeeds() {
        assertThat(parse("none")).isEqualTo(130.0);
        assertThat(parse("walk")).isEqualTo(7.0);
        assertThat(parse("DE:urban")).isEqualTo(50.0);
        assertThat(parse("DE:rural")).isEqualTo(100.0);
        assertThat(parse("DE:motorway")).isEqualTo(130.0);
        assertThat(parse("DE:living_street")).isEqualTo(7.0);
        assertThat(parse("AT:urban")).isEqualTo(50.0);
        assertThat(parse("CH:motorway")).isEqualTo(120.0);
        assertThat(parse("DE:zone30")).isEqualTo(30.0);
        assertThat(parse("DE:zone:20")).isEqualTo(20.0);
        assertThat(warnings.count()).isZero();
    }

    @Test
    void signalsAndVariableAreUnknownWithoutWarning() {
        assertThat(parse("signals")).isNaN();
        assertThat(parse("variable")).isNaN();
        assertThat(parse(null)).isNaN();
        assertThat(warnings.count()).isZero();
    }

    @Test
    void unreadableValuesAreNaNWithACountedWarning() {
        assertThat(parse("fast")).isNaN();
        assertThat(parse("50;30")).isNaN();
        assertThat(parse("0")).isNaN();
        assertThat(parse("999")).isNaN();
        assertThat(parse("XX:urban")).isNaN();
        assertThat(parse("")).isNaN();
        assertThat(warnings.count()).isEqualTo(6);
        assertThat(warnings.first().get(0)).isEqualTo("way 42: cannot read maxspeed='fast' (expected a number, a"
                + " number with mph/knots, none, walk or a code such as DE:urban); the road's class speed is used"
                + " instead");
        assertThat(warnings.first().get(2)).contains("maxspeed='0' (it is not a plausible speed)");
        assertThat(warnings.first().get(4)).contains("maxspeed='XX:urban' (the code is not listed under"
                + " implicit_maxspeed_kmh in config/roads.yaml; add it there)");
    }

    @Test
    void warningsBeyondTheKeptNumberAreCountedNotKept() {
        ImportWarnings few = new ImportWarnings(2);
        MaxSpeedParser p = new MaxSpeedParser(RoadConfig.load(), few);
        for (int i = 0; i < 5; i++) {
            p.parse("bad" + i, i, "maxspeed");
        }
        assertThat(few.count()).isEqualTo(5);
        assertThat(few.first()).hasSize(2);
    }
}
