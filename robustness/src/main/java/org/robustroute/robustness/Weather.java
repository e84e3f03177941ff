package org.robustroute.robustness;

import org.robustroute.robustness.model.Wetness;

/**
 * Weather settings (MODELS.md section 10), from {@code config/weather/NAME.yaml} or the weather dialog.
 *
 * @param seasonMoisturePct  seasonal soil moisture w0, percent (mass of water / mass of dry soil)
 * @param rain24hMm          rain in the last 24 h, mm
 * @param temperatureC       air temperature, degrees C
 * @param daysBelowZero      days the temperature has stayed below 0 C
 * @param iceThicknessCm     ice thickness on lakes, cm
 * @param wetnessModel       wetness model, or null for the default of {@code config/surfaces.yaml}
 * @param freezingIndexCDays freezing index F, degree-days below 0 C, for the frost depth; NaN to take days below
 *                           zero times the negative temperature (MODELS.md section 7). A positive F with a
 *                           temperature above 0 means frost still in the ground: a thaw.
 */
public record Weather(String name, double seasonMoisturePct, double rain24hMm, double temperatureC,
                      double daysBelowZero, double iceThicknessCm, Wetness.Model wetnessModel,
                      double freezingIndexCDays) {

    /** Weather without a given freezing index. */
    public Weather(String name, double seasonMoisturePct, double rain24hMm, double temperatureC,
                   double daysBelowZero, double iceThicknessCm, Wetness.Model wetnessModel) {
        this(name, seasonMoisturePct, rain24hMm, temperatureC, daysBelowZero, iceThicknessCm, wetnessModel,
                Double.NaN);
    }

    /** @return true when the last 24 h's precipitation fell as snow (below 0 C): it adds no soil moisture */
    public boolean precipitationIsSnow() {
        return temperatureC < 0 && rain24hMm > 0;
    }

    /** @return true when there was precipitation in the last 24 h */
    public boolean hadPrecipitation() {
        return rain24hMm > 0;
    }

    /** @return a copy with another moisture, for sensitivity tables */
    public Weather withSeasonMoisture(double pct) {
        return new Weather(name, pct, rain24hMm, temperatureC, daysBelowZero, iceThicknessCm, wetnessModel,
                freezingIndexCDays);
    }

    /** @return a copy with another temperature */
    public Weather withTemperature(double c) {
        return new Weather(name, seasonMoisturePct, rain24hMm, c, daysBelowZero, iceThicknessCm, wetnessModel,
                freezingIndexCDays);
    }

    /** @return a copy with another rain amount */
    public Weather withRain(double mm) {
        return new Weather(name, seasonMoisturePct, mm, temperatureC, daysBelowZero, iceThicknessCm, wetnessModel,
                freezingIndexCDays);
    }

    /** @return a copy with another ice thickness */
    public Weather withIce(double cm) {
        return new Weather(name, seasonMoisturePct, rain24hMm, temperatureC, daysBelowZero, cm, wetnessModel,
                freezingIndexCDays);
    }
}
