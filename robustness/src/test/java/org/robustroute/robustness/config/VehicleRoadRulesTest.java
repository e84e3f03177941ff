package org.robustroute.robustness.config;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.rules.AccessValue;
import org.robustroute.graph.rules.VehicleProfile;
import org.robustroute.robustness.TestConfig;
import org.robustroute.robustness.Vehicle;

/** The road-rule fields of the vehicle files: dimensions in tonnes and metres, access categories, permits. */
class VehicleRoadRulesTest {
    @TempDir
    Path tmp;

    Path truckWith(String replace, String by) throws IOException {
        String text = Files.readString(TestConfig.root().resolve("config/vehicles/radar-truck.yaml"));
        Path p = tmp.resolve("v.yaml");
        Files.writeString(p, text.replace(replace, by));
        return p;
    }

    @Test
    void radarTruckCountsAsHgvAndGoodsWithoutPermits() {
        VehicleProfile r = VehicleLoader.load(TestConfig.source(), "radar-truck").roadRules();
        assertThat(r.accessChain()).containsExactly("hgv", "goods", "motor_vehicle", "vehicle", "access");
        assertThat(r.permits()).isEmpty();
        assertThat(r.massT()).isEqualTo(15);
        assertThat(r.axleLoadT()).isEqualTo(5);
        assertThat(r.heightM()).isEqualTo(2.9);
        assertThat(r.widthM()).isEqualTo(2.5);
        assertThat(r.lengthM()).isEqualTo(8);
        assertThat(r.militaryClass()).isNaN();
    }

    @Test
    void trackedCarrierHasItsMilitaryLoadClassAndItsMassAsAxleLoad() {
        Vehicle v = VehicleLoader.load(TestConfig.source(), "tracked-carrier");
        assertThat(v.roadRules().militaryClass()).isEqualTo(13);
        assertThat(v.roadRules().axleLoadT()).isCloseTo(12.3, within(1e-9));
    }

    @Test
    void operatorMayAddPermitsPerVehicle() throws IOException {
        Path p = truckWith("access_permits: []", "access_permits: [forestry, private]");
        VehicleProfile r = VehicleLoader.load(TestConfig.source(), p.toString()).roadRules();
        assertThat(r.permits()).containsExactlyInAnyOrder(AccessValue.FORESTRY, AccessValue.PRIVATE);
        assertThat(r.accessChain().get(0)).as("a permit category is asked first").isEqualTo("forestry");
    }

    @Test
    void unknownCategoryIsRefusedWithTheKnownOnes() throws IOException {
        Path p = truckWith("access_categories: [hgv, goods]", "access_categories: [lorry]");
        assertThatThrownBy(() -> VehicleLoader.load(TestConfig.source(), p.toString()))
                .hasMessageStartingWith(p + ": field 'access_categories' names 'lorry', which is no category of"
                        + " config/access.yaml (access, vehicle, motor_vehicle");
    }

    @Test
    void unknownPermitIsRefused() throws IOException {
        Path p = truckWith("access_permits: []", "access_permits: [customers]");
        assertThatThrownBy(() -> VehicleLoader.load(TestConfig.source(), p.toString()))
                .hasMessage(p + ": field 'access_permits' names 'customers'; allowed permits: private, agricultural,"
                        + " forestry, emergency");
    }
}
