package org.robustroute.robustness.model;

import java.util.Arrays;

/**
 * A soil given as measured points (w, c, phi), interpolated linearly in moisture and held constant beyond the
 * first and last point. A soil that is weak when dry as well as when wet is simply one whose cohesion peaks
 * between its ends.
 */
public final class TableSoil implements Soil {
    private final String name;
    private final double[] w;
    private final double[] c;
    private final double[] phi;
    private final double unitWeight;
    private final double dryDensity;

    /**
     * @param moisturePct strictly increasing moisture contents, percent
     * @param cohesionKpa cohesion at each, kPa
     * @param phiDeg      friction angle at each, degrees
     */
    public TableSoil(String name, double[] moisturePct, double[] cohesionKpa, double[] phiDeg, double unitWeightKnM3,
                     double dryDensityKgM3) {
        int n = moisturePct.length;
        if (n == 0 || n != cohesionKpa.length || n != phiDeg.length) {
            throw new IllegalArgumentException("soil " + name + ": the w, c and phi lists must be non-empty and equal");
        }
        for (int i = 1; i < moisturePct.length; i++) {
            if (!(moisturePct[i] > moisturePct[i - 1])) {
                throw new IllegalArgumentException("soil " + name + ": moisture points must increase");
            }
        }
        this.name = name;
        this.w = moisturePct.clone();
        this.c = cohesionKpa.clone();
        this.phi = phiDeg.clone();
        this.unitWeight = unitWeightKnM3;
        this.dryDensity = dryDensityKgM3;
    }

    private double interpolate(double[] v, double x) {
        if (x <= w[0]) {
            return v[0];
        }
        if (x >= w[w.length - 1]) {
            return v[v.length - 1];
        }
        int i = Arrays.binarySearch(w, x);
        if (i >= 0) {
            return v[i];
        }
        int hi = -i - 1;
        int lo = hi - 1;
        double t = (x - w[lo]) / (w[hi] - w[lo]);
        return v[lo] + t * (v[hi] - v[lo]);
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public double phiDeg(double moisturePct) {
        return interpolate(phi, moisturePct);
    }

    @Override
    public double cohesionKpa(double moisturePct) {
        return Math.max(0, interpolate(c, moisturePct));
    }

    @Override
    public double unitWeightKnM3() {
        return unitWeight;
    }

    @Override
    public double dryDensityKgM3() {
        return dryDensity;
    }
}
