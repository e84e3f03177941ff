package org.robustroute.robustness.model;

/**
 * The pressure a wheel or track puts on the ground and the width of the contact, which is the foundation width B
 * of the bearing capacity formula.
 *
 * @param pressureKpa ground pressure, kPa
 * @param widthM      contact width, metres
 */
public record ContactPressure(double pressureKpa, double widthM) {
}
