package org.robustroute.graph.routing;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.PriorityQueue;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The bucket queue under the monotone use a label-correcting search makes of it. */
class BucketQueueTest {
    @Test
    void withoutAShiftItPopsTheKeysAPriorityQueueDoesAlsoBeyondTheRing() {
        for (long seed = 1; seed <= 20; seed++) {
            Random r = new Random(seed);
            // a ring of 4 buckets of 1: most keys wait in the overflow first
            BucketQueue queue = new BucketQueue(0, 2);
            PriorityQueue<Long> ref = new PriorityQueue<>();
            int last = 0;
            int spread = seed % 2 == 0 ? 6 : 100_000;
            for (int step = 0; step < 5000; step++) {
                if (ref.isEmpty() || r.nextInt(3) > 0) {
                    int key = (int) Math.min(Integer.MAX_VALUE - 1L, last + (long) r.nextInt(spread));
                    queue.push(key, step);
                    ref.add((long) key << 32 | step);
                } else {
                    int got = BucketQueue.key(queue.pop());
                    assertThat(got).as("seed %d step %d", seed, step).isEqualTo((int) (ref.poll() >>> 32));
                    last = got;
                }
            }
            while (!ref.isEmpty()) {
                assertThat(BucketQueue.key(queue.pop())).isEqualTo((int) (ref.poll() >>> 32));
            }
            assertThat(queue.isEmpty()).isTrue();
        }
    }

    @Test
    void withAShiftItPopsInTheOrderOfTheHighBitsAndLosesNoPair() {
        Random r = new Random(9);
        BucketQueue queue = new BucketQueue(4, 3);
        List<Long> pushed = new ArrayList<>();
        List<Long> popped = new ArrayList<>();
        int last = 0;
        for (int step = 0; step < 20000; step++) {
            if (queue.isEmpty() || r.nextBoolean()) {
                // at or after the bucket last popped from, up to past the ring's 8 buckets of 16
                int key = (last & ~15) + r.nextInt(300);
                queue.push(key, -step);
                pushed.add((long) key << 32 | (-step & 0xffffffffL));
            } else {
                long pair = queue.pop();
                assertThat(BucketQueue.key(pair) >>> 4).as("step %d", step).isGreaterThanOrEqualTo(last >>> 4);
                last = BucketQueue.key(pair);
                popped.add(pair);
            }
        }
        while (!queue.isEmpty()) {
            popped.add(queue.pop());
        }
        assertThat(popped).containsExactlyInAnyOrderElementsOf(pushed);
        assertThat(BucketQueue.value(popped.get(popped.size() - 1))).isNotPositive();
    }

    @Test
    void aKeyBeforeTheBucketLastPoppedFromIsRefusedAndAnEmptyQueueSaysSo() {
        BucketQueue queue = new BucketQueue(3, 2);
        queue.push(21, 1);
        assertThat(BucketQueue.value(queue.pop())).isEqualTo(1);
        // 16 .. 23 is the bucket popped from: 17 may still come, 15 may not
        queue.push(17, 2);
        assertThatThrownBy(() -> queue.push(15, 3)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("bucket queue key 15 is before the bucket last popped from, 16 on");
        assertThat(BucketQueue.key(queue.pop())).isEqualTo(17);
        assertThatThrownBy(queue::pop).isInstanceOf(IllegalStateException.class).hasMessage("bucket queue is empty");
        assertThatThrownBy(() -> new BucketQueue(32, 1)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("bucket queue shift must be 0..31 and window 0..16 bits, got 32 and 1");
    }
}
