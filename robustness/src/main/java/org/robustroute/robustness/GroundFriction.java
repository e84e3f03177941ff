package org.robustroute.robustness;

import org.robustroute.robustness.config.ModelSettings;
import org.robustroute.robustness.model.FrictionSurface;
import org.robustroute.robustness.model.FrictionTable;
import org.robustroute.robustness.model.Wetness;

/**
 * The friction a surface offers under a weather (MODELS.md sections 4 and 7): frozen ground, or precipitation
 * below 0 C (snow), turns off-road into snow; below 0 C after precipitation, wet paved and gravel roads turn to
 * ice; otherwise mu moves from dry to wet with the wetness model.
 */
public final class GroundFriction {
    private final FrictionTable table;
    private final Wetness wetness;
    private final Weather weather;
    private final boolean frozenGround;
    private final double wetShare;

    public GroundFriction(ModelSettings settings, Weather weather) {
        this.table = settings.friction();
        Wetness w = settings.wetness();
        this.wetness = weather.wetnessModel() == null ? w : w.withModel(weather.wetnessModel());
        this.weather = weather;
        this.frozenGround = isFrozenGround(weather, settings.soils().frostMinDays());
        this.wetShare = wetness.wetShare(weather.rain24hMm());
    }

    /** @return true when the temperature has stayed below 0 C for at least the configured days */
    public static boolean isFrozenGround(Weather w, double minDays) {
        return w.temperatureC() < 0 && w.daysBelowZero() >= minDays;
    }

    /** @return the wet share s in [0, 1] of the weather's rain */
    public double wetShare() {
        return wetShare;
    }

    /** @return what the weather makes of the stored surface */
    public FrictionSurface effective(FrictionSurface stored) {
        boolean freezing = weather.temperatureC() < 0;
        if (stored == FrictionSurface.OFFROAD && (frozenGround || weather.precipitationIsSnow())) {
            return FrictionSurface.SNOW;
        }
        // wet gravel freezes as wet asphalt does (MODELS.md 7): a film of ice on the stones
        if ((stored.isPaved() || stored == FrictionSurface.GRAVEL) && freezing && weather.hadPrecipitation()
                && wetShare > 0) {
            return FrictionSurface.ICE;
        }
        return stored;
    }

    /** @return mu of the stored surface under the weather */
    public double mu(FrictionSurface stored) {
        return table.mu(effective(stored), wetShare);
    }

    /** @return mu of the surface dry (s = 0), ignoring frost */
    public double muDry(FrictionSurface s) {
        return table.dry(s);
    }

    /** @return mu of the surface fully wet (s = 1), ignoring frost */
    public double muWet(FrictionSurface s) {
        return table.wet(s);
    }
}
