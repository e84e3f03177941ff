package org.robustroute.robustness;

import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.RiskWeighting;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Surface;
import org.robustroute.graph.rules.RuleVerdicts;
import org.robustroute.graph.rules.RulesWeighting;
import org.robustroute.robustness.config.ModelSettings;
import org.robustroute.robustness.config.SoilCatalog;
import org.robustroute.robustness.exposure.EdgeExposure;
import org.robustroute.robustness.exposure.ElevationModel;
import org.robustroute.robustness.exposure.GridElevationModel;
import org.robustroute.robustness.exposure.LineOfSight;
import org.robustroute.robustness.model.FrictionSurface;
import org.robustroute.robustness.model.GoldIce;
import org.robustroute.robustness.model.ProbabilityForm;
import org.robustroute.robustness.model.SlopeLimits;
import org.robustroute.robustness.model.SlopeSpeed;
import org.robustroute.robustness.model.Soil;
import org.robustroute.robustness.model.SuccessProbability;

/**
 * Travel time and risk of every edge for one vehicle, weather and set of threats (MODELS.md). Everything is worked
 * out once in the constructor into per-edge arrays, so {@link #weight} is an array read; a new weather means a new
 * weighting over the same graph, never a new graph.
 * <p>
 * An edge is closed (+Infinity) when its road class is not drivable, its land class is impassable for the vehicle,
 * it crosses water without ice thick enough by Gold's formula, its grade reaches the climbing limit atan(mu), its
 * cross-slope reaches the smaller of the tipping angle and the sliding angle atan(mu), the soil does not carry the
 * vehicle, a factor's success probability is below {@code edges.min_success_probability}, it touches a no-go zone,
 * or a road rule closes it to the vehicle (a limit below its size or mass, an access tag, a barrier, a banned turn:
 * {@link RuleVerdicts}), or it is destination-only and away from the ends of the route ({@link #withDestinationsAt};
 * a weighting not yet told the ends leaves destination-only roads open). Otherwise its time is {@code length / v} with
 * {@code v = v0 cos(pi/2 theta / theta_max)}, and its cost adds the penalty-zone seconds.
 * <p>
 * {@link #risk} is the edge-additive search cost of MODELS.md section 2 for the success probability (product of
 * slope, bearing and exposure): {@code (l_e / L_slope)(-ln P_slope) + (l_e / L_bearing)(-ln P_bearing)
 * - ln P_exposure}. Slope and bearing uncertainties are shared over a correlation length, so an edge counts as
 * the share l_e / L_c of one independent trial; exposure is already an integral over time. The exact route figure
 * ({@link org.robustroute.robustness.index.RouteRobustness}) adds the per-unit term, so a path's risk sum is a lower
 * bound of its -ln success probability, used only to find candidates.
 * <p>
 * {@link #groundUnit} names the ground of an edge for the ground units of MODELS.md section 2: what carries the
 * vehicle and shares one moisture or DEM error. Decision: terrain edges are grouped by soil (land classes over the
 * same soil share the moisture error; the land class only sets the speed), road edges by surface (gravel, asphalt,
 * ...), water crossings on their own. The weather is the same for the whole graph, so the wetness state needs no
 * key of its own.
 */
public final class ConditionsWeighting implements RiskWeighting {
    /** Factor names of the index. */
    public static final String SLOPE = "slope";
    public static final String BEARING = "bearing";
    public static final String EXPOSURE = "exposure";
    /** Closed reason of an edge that touches a no-go zone (and is open otherwise). */
    public static final String NO_GO = "inside a no-go zone";
    /** Closed-reason placeholder while filling the arrays; {@link #explain} works out the words. */
    private static final String CLOSED = "closed";

    private final Graph graph;
    private final Conditions conditions;
    private final FastestWeighting flat;
    private final GroundFriction friction;
    private final BearingAssessment[] bearingByClass;
    /** The unpaved roads' soil on a track of mixed hard and soft material (grade3), at its reduced moisture. */
    private final BearingAssessment mixedTrackBearing;
    /** sigma_theta for the grades of this graph's DEM (ModelSettings.slopeSigmaDeg(pixel)), degrees. */
    private final double slopeSigmaDeg;
    private final EdgeExposure exposure;
    private final RuleVerdicts rules;
    private final double[] weight;
    private final double[] time;
    private final float[] pSlope;
    private final float[] pBearing;
    private final float[] pExposure;
    private final double[] risk;
    private final int[] ground;
    private final double minWeightPerMetre;
    /** Destination-only edges closed because they are away from the route's ends; null: none closed. */
    private final java.util.BitSet closedDestinations;
    /** The weighting with every destination-only edge open that this one derives from (itself if none). */
    private final ConditionsWeighting unrestricted;
    /** Of the unrestricted weighting: its open destination-only edges (null until asked) and its latest closure. */
    private volatile int[] destinationEdges;
    private volatile ConditionsWeighting lastLimited;

    /** Binds conditions to a graph, with line of sight over the elevations of the graph's nodes. */
    public ConditionsWeighting(Graph graph, RoadSpeeds speeds, Conditions conditions) {
        this(graph, speeds, conditions, null);
    }

    /**
     * @param dem ground elevations for line of sight; null to use the graph's node elevations
     */
    public ConditionsWeighting(Graph graph, RoadSpeeds speeds, Conditions conditions, ElevationModel dem) {
        this.graph = graph;
        this.conditions = conditions;
        Vehicle v = conditions.vehicle();
        ModelSettings s = conditions.settings();
        this.flat = new FastestWeighting(graph, speeds, v.topSpeedKmh(), v.offRoadSpeedKmh());
        this.friction = new GroundFriction(s, conditions.weather());
        this.rules = v.roadRules() == null ? null : new RuleVerdicts(graph, v.roadRules());
        this.closedDestinations = null;
        this.unrestricted = this;
        this.bearingByClass = new BearingAssessment[256];
        this.slopeSigmaDeg = s.slopeSigmaDeg(demPixelM(graph));
        BearingModel bearing = new BearingModel(s, v);
        SoilCatalog soils = s.soils();
        for (int c = 0; c < 256; c++) {
            bearingByClass[c] = bearing.assess(soils.soilFor(c), conditions.weather());
        }
        Soil roadSoil = soils.soilFor(LasClass.NONE);
        this.mixedTrackBearing = bearing.assessAt(roadSoil,
                soils.mixedTrack().moisturePct(bearing.moisture(roadSoil, conditions.weather())), conditions.weather());
        if (conditions.threats().isEmpty()) {
            exposure = new EdgeExposure(graph, conditions.threats(), v.widthM(), v.lengthM(), s.targetHeightM(),
                    new LineOfSight(null, s.lineOfSightStepM()), s.edgeSampleStepM());
        } else {
            ElevationModel model = dem != null ? dem : GridElevationModel.of(graph, s.lineOfSightStepM());
            exposure = new EdgeExposure(graph, conditions.threats(), v.widthM(), v.lengthM(), s.targetHeightM(),
                    new LineOfSight(model, s.lineOfSightStepM()), s.edgeSampleStepM());
        }
        java.util.Map<String, Integer> soilIndex = new java.util.HashMap<>();
        for (String name : soils.soils().keySet()) {
            soilIndex.put(name, soilIndex.size());
        }
        int m = graph.edgeCount();
        weight = new double[m];
        time = new double[m];
        pSlope = new float[m];
        pBearing = new float[m];
        pExposure = new float[m];
        risk = new double[m];
        ground = new int[m];
        double minPerMetre = Double.POSITIVE_INFINITY;
        for (int e = 0; e < m; e++) {
            if (!graph.isEdge(e)) {
                // an id without an edge (implicit terrain grid): closed, success probability 0, no ground unit
                weight[e] = Double.POSITIVE_INFINITY;
                time[e] = Double.POSITIVE_INFINITY;
                risk[e] = Double.POSITIVE_INFINITY;
                ground[e] = -1;
                continue;
            }
            EdgeState st = compute(e, false);
            weight[e] = st.weight();
            time[e] = st.timeS();
            pSlope[e] = (float) st.pSlope();
            pBearing[e] = (float) st.pBearing();
            pExposure[e] = (float) st.pExposure();
            // from the stored (float) probabilities, so that path risk and route index agree exactly
            double len = graph.length(e);
            risk[e] = st.open() ? riskOf(len, pSlope[e], pBearing[e], pExposure[e]) : Double.POSITIVE_INFINITY;
            ground[e] = groundKey(e, soilIndex);
            if (len > 0 && st.weight() < Double.POSITIVE_INFINITY) {
                minPerMetre = Math.min(minPerMetre, st.weight() / len);
            }
        }
        // exact minimum over the edges: a valid lower bound; 0 when no edge can be driven
        this.minWeightPerMetre = minPerMetre == Double.POSITIVE_INFINITY ? 0 : minPerMetre;
    }

    private double riskOf(double lengthM, double ps, double pb, double pe) {
        ModelSettings s = conditions.settings();
        // a certain factor adds exactly 0 (never 0 * Infinity for a zero-length edge)
        double r = 0;
        if (ps < 1) {
            r -= lengthM / s.slopeCorrelationM() * Math.log(ps);
        }
        if (pb < 1) {
            r -= lengthM / s.bearingCorrelationM() * Math.log(pb);
        }
        if (pe < 1) {
            r -= Math.log(pe);
        }
        return r;
    }

    /** Ground key of an edge: 0 water, 1 + 2 * soil for terrain, 2 + 2 * surface for roads. */
    private int groundKey(int e, java.util.Map<String, Integer> soilIndex) {
        EdgeKind kind = graph.edgeKind(e);
        boolean offRoad = kind.isOffRoad();
        int landClass = graph.landClass(e);
        if (offRoad && landClass == LasClass.NONE) {
            landClass = LasClass.UNCLASSIFIED;
        }
        boolean water = !graph.hasFlag(e, EdgeFlags.BRIDGE)
                && (graph.hasFlag(e, EdgeFlags.WATER) || (offRoad && landClass == LasClass.WATER));
        if (water) {
            return 0;
        }
        if (offRoad) {
            Integer soil = soilIndex.get(conditions.settings().soils().soilFor(landClass).name());
            return 1 + 2 * (soil == null ? 0 : soil);
        }
        return 2 + 2 * graph.surface(e).ordinal();
    }

    /** Works out one edge from scratch; used to fill the arrays and to explain an edge. */
    private EdgeState compute(int e, boolean explain) {
        Vehicle v = conditions.vehicle();
        ModelSettings s = conditions.settings();
        Weather w = conditions.weather();
        EdgeKind kind = graph.edgeKind(e);
        boolean offRoad = kind.isOffRoad();
        int landClass = graph.landClass(e);
        if (offRoad && landClass == LasClass.NONE) {
            landClass = LasClass.UNCLASSIFIED;
        }
        boolean water = !graph.hasFlag(e, EdgeFlags.BRIDGE)
                && (graph.hasFlag(e, EdgeFlags.WATER) || (offRoad && landClass == LasClass.WATER));
        FrictionSurface stored = offRoad ? FrictionSurface.OFFROAD : FrictionSurface.of(graph.surface(e));
        // a grade3 track grips like gravel, and its soil part carries with a reduced moisture effect (MODELS.md 4)
        boolean mixed = !offRoad && graph.surface(e) == Surface.MIXED;
        FrictionSurface surface = water ? FrictionSurface.ICE : friction.effective(stored);
        double mu = water ? s.friction().dry(FrictionSurface.ICE) : friction.mu(stored);
        double climbMax = SlopeLimits.climbAngle(mu);
        // the cross-slope limit is the smaller of tipping and sliding sideways on the same friction (MODELS.md 3)
        double tipAngle = v.tippingAngleRad();
        double slideAngle = SlopeLimits.climbAngle(mu);
        boolean slides = slideAngle < tipAngle;
        double tip = Math.min(tipAngle, slideAngle);
        float g = graph.grade(e);
        float cs = graph.crossSlope(e);
        double theta = Float.isNaN(g) ? 0 : SlopeLimits.angleOf(g);
        double phi = Float.isNaN(cs) ? 0 : SlopeLimits.angleOf(cs);
        double sigma = slopeSigmaDeg;
        ProbabilityForm form = s.probabilityForm();
        double ps = SuccessProbability.additive(form, Math.toDegrees(climbMax - theta), sigma)
                * SuccessProbability.additive(form, Math.toDegrees(tip - phi), sigma);

        String closed = null;
        boolean impassable = false;
        double v0;
        if (offRoad || water) {
            int cls = water ? LasClass.WATER : landClass;
            v0 = v.offRoadSpeedKmh() / 3.6 * v.speedFactor(cls);
            impassable = !v.passable(cls);
            if (impassable) {
                closed = explain ? "land class " + cls + " is impassable for " + v.name() : CLOSED;
            }
        } else {
            v0 = flat.speedMs(e);
            if (!(v0 > 0)) {
                closed = explain ? "road class " + graph.roadClass(e).osmValue() + " is not drivable" : CLOSED;
            }
        }

        BearingAssessment bearing = null;
        double pb = 1;
        double iceNeeded = Double.NaN;
        if (water) {
            iceNeeded = GoldIce.requiredThicknessCm(v.massKg(), s.goldAKgPerCm2());
            // the ice thickness is the weather's statement about the lakes (MODELS.md section 7)
            double h = w.iceThicknessCm();
            pb = h <= 0 ? 0 : SuccessProbability.additive(s.probabilityForm(), h - iceNeeded, s.iceSigmaCm());
            if (closed == null && !(h >= iceNeeded)) {
                closed = !explain ? CLOSED : h <= 0 ? "open water" : String.format(java.util.Locale.ROOT,
                        "ice %.1f cm is thinner than the %.1f cm the vehicle needs", h, iceNeeded);
            }
        } else if ((stored == FrictionSurface.OFFROAD || mixed) && (offRoad || s.bearingOnUnpavedRoads())) {
            bearing = mixed ? mixedTrackBearing : bearingByClass[offRoad ? landClass : LasClass.NONE];
            pb = bearing.probability();
            if (closed == null && (pb <= 0 || pb < s.minEdgeProbability())) {
                closed = !explain ? CLOSED : String.format(java.util.Locale.ROOT,
                        "soil does not carry the vehicle (P %.4f): %s", pb, bearing.reason());
            }
        }

        if (closed == null && theta >= climbMax) {
            closed = !explain ? CLOSED : String.format(java.util.Locale.ROOT,
                    "grade %.1f deg reaches the %.1f deg limit on %s",
                    Math.toDegrees(theta), Math.toDegrees(climbMax), surface.configName());
        }
        if (closed == null && phi >= tip) {
            closed = !explain ? CLOSED : String.format(java.util.Locale.ROOT,
                    "cross-slope %.1f deg reaches the %s angle %.1f deg",
                    Math.toDegrees(phi), slides ? "sliding" : "tipping", Math.toDegrees(tip));
        }
        double minP = s.minEdgeProbability();
        if (closed == null && (ps < minP || pb < minP)) {
            closed = !explain ? CLOSED : String.format(java.util.Locale.ROOT,
                    "success probability below %.2f (slope %.3f, bearing %.3f)",
                    minP, ps, pb);
        }
        if (closed == null && exposure.noGo(e)) {
            closed = NO_GO;
        }
        if (closed == null && rules != null && rules.verdict(e) == RuleVerdicts.CLOSED) {
            closed = explain ? rules.explain(e) : CLOSED;
        }
        if (closed == null && closedDestinations != null && closedDestinations.get(e)) {
            closed = !explain ? CLOSED : rules.explain(e) + "; open only around the start and end of a route";
        }
        // ground the vehicle cannot cross at all fails the bearing factor, and a no-go zone the exposure factor,
        // so that the index of a route scored under other conditions shows them
        if (impassable) {
            pb = 0;
        }
        boolean noGo = exposure.noGo(e);
        double speed = closed == null ? SlopeSpeed.speed(v0, theta, climbMax) : 0;
        double len = graph.length(e);
        double t = closed == null && speed > 0 ? len / speed : (len == 0 && closed == null ? 0
                : Double.POSITIVE_INFINITY);
        if (closed == null && t == Double.POSITIVE_INFINITY) {
            closed = "speed 0";
        }
        double pe = noGo ? 0 : 1;
        if (closed == null && exposure.hazardMetres(e) > 0) {
            pe = Math.exp(-exposure.hazardMetres(e) / speed);
        }
        double penalty = exposure.penaltyRate(e);
        double cost = closed == null ? t * (1 + penalty) : Double.POSITIVE_INFINITY;
        return new EdgeState(e, closed, surface, mu, Math.toDegrees(climbMax), Math.toDegrees(theta),
                Math.toDegrees(phi), Math.toDegrees(tip), v0 * 3.6, speed * 3.6, closed == null ? t
                : Double.POSITIVE_INFINITY, cost, ps, pb, pe, bearing, water ? w.iceThicknessCm() : Double.NaN,
                iceNeeded, exposure.worstThreat(e), penalty);
    }

    /** A copy with other weights, times and risks (the destination-only edges closed away from the ends). */
    private ConditionsWeighting(ConditionsWeighting o, double[] weight, double[] time, double[] risk,
                                java.util.BitSet closedDestinations) {
        this.graph = o.graph;
        this.conditions = o.conditions;
        this.flat = o.flat;
        this.friction = o.friction;
        this.bearingByClass = o.bearingByClass;
        this.mixedTrackBearing = o.mixedTrackBearing;
        this.slopeSigmaDeg = o.slopeSigmaDeg;
        this.exposure = o.exposure;
        this.rules = o.rules;
        this.weight = weight;
        this.time = time;
        this.pSlope = o.pSlope;
        this.pBearing = o.pBearing;
        this.pExposure = o.pExposure;
        this.risk = risk;
        this.ground = o.ground;
        // closing edges only raises costs: the minimum stays a lower bound
        this.minWeightPerMetre = o.minWeightPerMetre;
        this.closedDestinations = closedDestinations;
        this.unrestricted = o.unrestricted;
    }

    /**
     * Destination-only roads are open only at the start or end of a route (as GraphHopper and OSRM treat them):
     * in the zones of destination-only edges connected to the edges the route's points snap to
     * ({@link RulesWeighting#destinationZones}). Every search of the route (alternatives, the default route, the
     * Pareto front, roadblock detours) should run on the weighting this returns.
     *
     * @param endEdges the edges of the route's snapped points (start, via points, destination)
     * @return a weighting that closes every other destination-only edge (whatever ends an earlier call gave); the
     * unrestricted one when nothing is to be closed
     */
    public ConditionsWeighting withDestinationsAt(int... endEdges) {
        if (rules == null) {
            return this;
        }
        java.util.BitSet open = RulesWeighting.destinationZones(rules, endEdges);
        ConditionsWeighting u = unrestricted;
        java.util.BitSet closing = new java.util.BitSet();
        for (int e : u.destinationEdges()) {
            if (!open.get(e)) {
                closing.set(e);
            }
        }
        if (closing.isEmpty()) {
            return u;
        }
        // most routes end on no destination-only street, so one closure serves the next search too (the editor
        // re-routes on every drag): the per-edge arrays are copied only when the closed edges change
        ConditionsWeighting last = u.lastLimited;
        if (last != null && last.closedDestinations.equals(closing)) {
            return last;
        }
        // from the unrestricted arrays: the zones are those of these ends only
        double[] w = u.weight.clone();
        double[] t = u.time.clone();
        double[] r = u.risk.clone();
        for (int e = closing.nextSetBit(0); e >= 0; e = closing.nextSetBit(e + 1)) {
            w[e] = Double.POSITIVE_INFINITY;
            t[e] = Double.POSITIVE_INFINITY;
            r[e] = Double.POSITIVE_INFINITY;
        }
        ConditionsWeighting limited = new ConditionsWeighting(this, w, t, r, closing);
        u.lastLimited = limited;
        return limited;
    }

    /** @return the open destination-only edges of the unrestricted weighting, found once (few, even on a region) */
    private int[] destinationEdges() {
        int[] d = destinationEdges;
        if (d == null) {
            org.robustroute.graph.util.IntList list = new org.robustroute.graph.util.IntList();
            for (int e = 0, m = graph.edgeCount(); e < m; e++) {
                if (graph.isEdge(e) && rules.verdict(e) == RuleVerdicts.DESTINATION
                        && weight[e] < Double.POSITIVE_INFINITY) {
                    list.add(e);
                }
            }
            d = list.toArray();
            destinationEdges = d;
        }
        return d;
    }

    @Override
    public Graph graph() {
        return graph;
    }

    /** @return the conditions this weighting was built from */
    public Conditions conditions() {
        return conditions;
    }

    @Override
    public double weight(int edge) {
        return weight[edge];
    }

    @Override
    public double time(int edge) {
        return time[edge];
    }

    @Override
    public double risk(int edge) {
        return risk[edge];
    }

    /** @return the ground key of the edge: edges of one key in a row form one ground unit (MODELS.md section 2) */
    public int groundUnit(int edge) {
        return ground[edge];
    }

    /** @return the correlation length L_c of a factor (slope or bearing), metres; 0 for exposure (not grouped) */
    public double correlationLengthM(String factor) {
        return switch (factor) {
            case SLOPE -> conditions.settings().slopeCorrelationM();
            case BEARING -> conditions.settings().bearingCorrelationM();
            default -> 0;
        };
    }

    /** @return the edge's slope success probability (grade and cross-slope) */
    public double slopeProbability(int edge) {
        return pSlope[edge];
    }

    /** @return the edge's bearing success probability (soil or ice; 1 on paved ground) */
    public double bearingProbability(int edge) {
        return pBearing[edge];
    }

    /** @return the edge's exposure success probability over the whole edge at its speed */
    public double exposureProbability(int edge) {
        return pExposure[edge];
    }

    /** @return the success probability of the named factor on the edge (slope, bearing or exposure) */
    public double factorProbability(String factor, int edge) {
        return switch (factor) {
            case SLOPE -> pSlope[edge];
            case BEARING -> pBearing[edge];
            case EXPOSURE -> pExposure[edge];
            default -> throw new IllegalArgumentException("unknown factor " + factor);
        };
    }

    /** @return why the edge is open or closed and every factor's probability, worked out again */
    public EdgeState explain(int edge) {
        return compute(edge, true);
    }

    /** @return the road rules decided for the vehicle, or null when it has no road-rule profile */
    public RuleVerdicts roadRules() {
        return rules;
    }

    /** @return the largest DEM pixel side the graph's grades come from, metres (graph metadata), NaN when unknown */
    static double demPixelM(Graph graph) {
        String v = graph.metadata().get("terrain.dem.pixel_m");
        if (v == null) {
            return Double.NaN;
        }
        try {
            return Double.parseDouble(v);
        } catch (NumberFormatException e) {
            return Double.NaN;   // a hand-edited value: the file's sigma_theta without the pixel's growth
        }
    }

    /** @return sigma_theta of the slope factor for this graph's DEM, degrees */
    public double slopeSigmaDeg() {
        return slopeSigmaDeg;
    }

    /** @return the bearing assessment of the soil under a LAS class for this weather and vehicle */
    public BearingAssessment bearing(int landClass) {
        return bearingByClass[landClass];
    }

    @Override
    public double minWeightPerMetre() {
        return minWeightPerMetre;
    }

    @Override
    public String name() {
        return "conditions(" + conditions.vehicle().name() + ", " + conditions.weather().name() + ")";
    }
}
