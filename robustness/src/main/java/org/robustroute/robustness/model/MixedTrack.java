package org.robustroute.robustness.model;

/**
 * The soil part of a track of mixed hard and soft material ({@code tracktype=grade3}, MODELS.md section 4): the
 * unpaved roads' soil with a reduced moisture effect. The hard part (stones, gravel) holds no water and keeps its
 * strength, so the mixture behaves like its soil at a moisture pulled towards the soil's strongest state:
 * {@code w_eff = w_ref + f (w - w_ref)}. Decision: a linear pull with f = 0.5 and w_ref the black soil's cohesion
 * peak (12 %, Dong et al.), config in {@code soils.yaml} ({@code mixed_track}); no source gives the strength of a
 * graded track as a function of moisture. f = 1 makes a grade3 track a field, f = 0 a track that moisture never
 * weakens.
 *
 * @param referenceMoisturePct  w_ref, the moisture of the soil's strongest state, percent
 * @param moistureEffectFactor  f, the share of the moisture's distance from w_ref that the mixture feels (0 .. 1)
 */
public record MixedTrack(double referenceMoisturePct, double moistureEffectFactor) {
    /** @return the moisture the soil part of the track behaves at, percent, for the soil's moisture w (percent) */
    public double moisturePct(double soilMoisturePct) {
        return referenceMoisturePct + moistureEffectFactor * (soilMoisturePct - referenceMoisturePct);
    }
}
