package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.Test;

/** A benchmark line is valid JSON whatever its strings hold, with the numbers as before. */
class BenchJsonTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @Test
    void tabNewlineQuoteAndBackslashInAValueStillParse() throws Exception {
        String value = "a\tb\nc \"quoted\" back\\slash \u0001";
        String line = BenchJson.of("routing", "file").with("name", value).with("key\twith tab", 1).toString();
        assertThat(line).doesNotContain("\n").doesNotContain("\t");
        JsonNode n = JSON.readTree(line);
        assertThat(n.get("name").asText()).isEqualTo(value);
        assertThat(n.get("key\twith tab").asInt()).isEqualTo(1);
        assertThat(n.get("bench").asText()).isEqualTo("routing");
        assertThat(n.get("metric").asText()).isEqualTo("file");
    }

    @Test
    void numbersKeepFourDecimalsAndNonFiniteIsNull() throws Exception {
        String line = BenchJson.of("b", "m").with("value", 12.345678).with("n", 7).with("big", 1234567890123L)
                .with("ok", true).with("nan", Double.NaN).with("inf", Double.POSITIVE_INFINITY).with("none", null)
                .toString();
        assertThat(line).isEqualTo("{\"bench\":\"b\",\"metric\":\"m\",\"value\":12.3457,\"n\":7,"
                + "\"big\":1234567890123,\"ok\":true,\"nan\":null,\"inf\":null,\"none\":null}");
        JsonNode n = JSON.readTree(line);
        assertThat(n.get("value").asDouble()).isEqualTo(12.3457);
        assertThat(n.get("nan").isNull()).isTrue();
    }
}
