package org.robustroute.graph;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class InputLimitsTest {
    @Test
    void refusalNamesTheLimitAndHowToRaiseIt() {
        assertThat(InputLimits.TIFF_BLOCK_MB.exceeded("x.tif has tiles of 20000 x 20000 pixels").getMessage())
                .isEqualTo("x.tif has tiles of 20000 x 20000 pixels, more than the limit of 256 MiB; if the file is"
                        + " right, raise the limit with -Drobustroute.limit.tiffBlockMb=N (for the robustroute"
                        + " launcher in ROBUSTROUTE_JAVA_OPTS)");
        assertThat(InputLimits.OSM_WAY_NODES.exceeded("w").getMessage()).startsWith("w, more than the limit of 100000;");
    }

    @Test
    void systemPropertyRaisesTheLimitAndAnUnusableOneIsIgnored() {
        try {
            System.setProperty("robustroute.limit.geojsonMb", "1024");
            assertThat(InputLimits.GEOJSON_MB.value()).isEqualTo(1024);
            assertThat(InputLimits.GEOJSON_MB.bytes()).isEqualTo(1024L << 20);
            System.setProperty("robustroute.limit.geojsonMb", "-3");
            assertThat(InputLimits.GEOJSON_MB.value()).isEqualTo(256);
            System.setProperty("robustroute.limit.geojsonMb", "lots");
            assertThat(InputLimits.GEOJSON_MB.value()).isEqualTo(256);
        } finally {
            System.clearProperty("robustroute.limit.geojsonMb");
        }
    }
}
