package org.robustroute.app.gui.map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class LatLonTest {
    @Test
    void parsesCommaOrSpaceSeparatedDegrees() {
        assertThat(LatLon.parse(" 49.97, 11.58 ")).isEqualTo(new LatLon(49.97, 11.58));
        assertThat(LatLon.parse("49.97 11.58")).isEqualTo(new LatLon(49.97, 11.58));
        assertThat(LatLon.parse(new LatLon(49.123456, 11.654321).format()))
                .isEqualTo(new LatLon(49.123456, 11.654321));
    }

    @Test
    void rejectsTextThatIsNotACoordinateWithAnExample() {
        assertThatThrownBy(() -> LatLon.parse("Bayreuth")).hasMessage(
                "'Bayreuth' is not a coordinate: type latitude, longitude in decimal degrees, for example "
                        + "49.9712, 11.5874");
        assertThatThrownBy(() -> LatLon.parse("49.9, east")).hasMessageContaining("not a number");
        assertThatThrownBy(() -> LatLon.parse("95, 11")).hasMessage("latitude 95 is outside -90..90 degrees");
        assertThatThrownBy(() -> LatLon.parse("49, 200")).hasMessage("longitude 200 is outside -180..180 degrees");
    }
}
