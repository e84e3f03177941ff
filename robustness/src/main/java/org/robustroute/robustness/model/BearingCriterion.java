package org.robustroute.robustness.model;

import java.util.Locale;

/**
 * What decides whether soft ground carries the vehicle (MODELS.md section 5), {@code bearing_criterion} in
 * {@code config/robustness.yaml}.
 * <p>
 * Why two: with c * Nc in Terzaghi's formula the black-soil cut-off sits near 32-34 % moisture for any vehicle
 * from 60 to 400 kPa (the study's "near binary" behaviour). Mobility practice compares the soil's rating cone
 * index with the vehicle cone index instead, whose spread over vehicles is wider.
 */
public enum BearingCriterion {
    /** Terzaghi's bearing capacity q_f (Oloo et al. form) against the ground pressure, the study's criterion. */
    TERZAGHI,
    /** The soil's rating cone index RCI(w) against the vehicle cone index VCI (NRMM): go where RCI >= VCI. */
    CONE_INDEX;

    /** @return the config name */
    public String configName() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** @return the criterion of a config name, or null */
    public static BearingCriterion parse(String s) {
        for (BearingCriterion c : values()) {
            if (c.configName().equals(s)) {
                return c;
            }
        }
        return null;
    }
}
