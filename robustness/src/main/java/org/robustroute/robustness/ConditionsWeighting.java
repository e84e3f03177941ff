package org.robustroute.robustness;

import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.RiskWeighting;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.rules.RuleVerdicts;
import org.robustroute.robustness.config.ModelSettings;
import org.robustroute.robustness.config.SoilCatalog;
import org.robustroute.robustness.exposure.EdgeExposure;
import org.robustroute.robustness.exposure.ElevationModel;
import org.robustroute.robustness.exposure.GridElevationModel;
import org.robustroute.robustness.exposure.LineOfSight;
import org.robustroute.robustness.index.CombinationMethod;
import org.robustroute.robustness.index.CombinationRule;
import org.robustroute.robustness.model.FrictionSurface;
import org.robustroute.robustness.model.GoldIce;
import org.robustroute.robustness.model.SlopeLimits;
import org.robustroute.robustness.model.SlopeSpeed;
import org.robustroute.robustness.model.SuccessProbability;

/**
 * Travel time and risk of every edge for one vehicle, weather and set of threats (MODELS.md). Everything is worked
 * out once in the constructor into per-edge arrays, so {@link #weight} is an array read; a new weather means a new
 * weighting over the same graph, never a new graph.
 * <p>
 * An edge is closed (+Infinity) when its road class is not drivable, its land class is impassable for the vehicle,
 * it crosses water without ice thick enough by Gold's formula, its grade reaches the climbing limit atan(mu), its
 * cross-slope reaches the tipping angle, the soil does not carry the vehicle, a factor's success probability is
 * below {@code edges.min_success_probability}, it touches a no-go zone, or a road rule closes it to the vehicle (a
 * limit below its size or mass, an access tag, a barrier, a banned turn: {@link RuleVerdicts}; destination-only
 * roads stay open here and are limited to the ends of a route by {@link org.robustroute.graph.rules.RulesWeighting}). Otherwise its time is
 * {@code length / v} with {@code v = v0 cos(pi/2 theta / theta_max)}, and its cost adds the penalty-zone seconds.
 * <p>
 * {@link #risk} is {@code -ln} of the edge's success probability combined over the slope, bearing and exposure
 * factors: the sum of the three {@code -ln P} for the product rule, their weighted mean for the geometric mean
 * (so that the risk of a path is additive and equals {@code -ln} of its index over these factors); the minimum
 * rule is not additive and uses the product.
 */
public final class ConditionsWeighting implements RiskWeighting {
    /** Factor names of the index. */
    public static final String SLOPE = "slope";
    public static final String BEARING = "bearing";
    public static final String EXPOSURE = "exposure";
    /** Closed-reason placeholder while filling the arrays; {@link #explain} works out the words. */
    private static final String CLOSED = "closed";

    private final Graph graph;
    private final Conditions conditions;
    private final FastestWeighting flat;
    private final GroundFriction friction;
    private final BearingAssessment[] bearingByClass = new BearingAssessment[256];
    private final EdgeExposure exposure;
    private final RuleVerdicts rules;
    private final double[] weight;
    private final double[] time;
    private final float[] pSlope;
    private final float[] pBearing;
    private final float[] pExposure;
    private final double[] risk;
    private final double minWeightPerMetre;
    private final double wSlope;
    private final double wBearing;
    private final double wExposure;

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
        BearingModel bearing = new BearingModel(s, v);
        SoilCatalog soils = s.soils();
        for (int c = 0; c < 256; c++) {
            bearingByClass[c] = bearing.assess(soils.soilFor(c), conditions.weather());
        }
        if (conditions.threats().isEmpty()) {
            exposure = new EdgeExposure(graph, conditions.threats(), v.widthM(), v.lengthM(), s.targetHeightM(),
                    new LineOfSight(null, s.lineOfSightStepM()), s.edgeSampleStepM());
        } else {
            ElevationModel model = dem != null ? dem : GridElevationModel.of(graph, s.lineOfSightStepM());
            exposure = new EdgeExposure(graph, conditions.threats(), v.widthM(), v.lengthM(), s.targetHeightM(),
                    new LineOfSight(model, s.lineOfSightStepM()), s.edgeSampleStepM());
        }
        CombinationRule rule = s.combination();
        boolean mean = rule.method() == CombinationMethod.GEOMETRIC_MEAN;
        double ws = mean ? rule.weight(SLOPE) : 1;
        double wb = mean ? rule.weight(BEARING) : 1;
        double we = mean ? rule.weight(EXPOSURE) : 1;
        double sum = ws + wb + we;
        if (sum <= 0) {
            ws = 1;
            wb = 1;
            we = 1;
            sum = 3;
        }
        wSlope = mean ? ws / sum : 1;
        wBearing = mean ? wb / sum : 1;
        wExposure = mean ? we / sum : 1;

        int m = graph.edgeCount();
        weight = new double[m];
        time = new double[m];
        pSlope = new float[m];
        pBearing = new float[m];
        pExposure = new float[m];
        risk = new double[m];
        double minPerMetre = Double.POSITIVE_INFINITY;
        for (int e = 0; e < m; e++) {
            EdgeState st = compute(e, false);
            weight[e] = st.weight();
            time[e] = st.timeS();
            pSlope[e] = (float) st.pSlope();
            pBearing[e] = (float) st.pBearing();
            pExposure[e] = (float) st.pExposure();
            // from the stored (float) probabilities, so that path risk and route index agree exactly
            risk[e] = st.open() ? riskOf(pSlope[e], pBearing[e], pExposure[e]) : Double.POSITIVE_INFINITY;
            double len = graph.length(e);
            if (len > 0 && st.weight() < Double.POSITIVE_INFINITY) {
                minPerMetre = Math.min(minPerMetre, st.weight() / len);
            }
        }
        // exact minimum over the edges: a valid lower bound; 0 when no edge can be driven
        this.minWeightPerMetre = minPerMetre == Double.POSITIVE_INFINITY ? 0 : minPerMetre;
    }

    private double riskOf(double ps, double pb, double pe) {
        return -(wSlope * Math.log(ps) + wBearing * Math.log(pb) + wExposure * Math.log(pe));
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
        FrictionSurface surface = water ? FrictionSurface.ICE : friction.effective(stored);
        double mu = water ? s.friction().dry(FrictionSurface.ICE) : friction.mu(stored);
        double climbMax = SlopeLimits.climbAngle(mu);
        double tip = v.tippingAngleRad();
        float g = graph.grade(e);
        float cs = graph.crossSlope(e);
        double theta = Float.isNaN(g) ? 0 : SlopeLimits.angleOf(g);
        double phi = Float.isNaN(cs) ? 0 : SlopeLimits.angleOf(cs);
        double sigma = s.slopeSigmaDeg();
        double ps = SuccessProbability.of(Math.toDegrees(climbMax - theta), sigma)
                * SuccessProbability.of(Math.toDegrees(tip - phi), sigma);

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
            pb = SuccessProbability.of(h - iceNeeded, s.iceSigmaCm());
            if (closed == null && !(h >= iceNeeded)) {
                closed = !explain ? CLOSED : h <= 0 ? "open water" : String.format(java.util.Locale.ROOT,
                        "ice %.1f cm is thinner than the %.1f cm the vehicle needs", h, iceNeeded);
            }
        } else if (stored == FrictionSurface.OFFROAD && (offRoad || s.bearingOnUnpavedRoads())) {
            bearing = bearingByClass[offRoad ? landClass : LasClass.NONE];
            pb = bearing.probability();
            if (closed == null && pb <= 0) {
                closed = explain ? "soil does not carry the vehicle: " + bearing.reason() : CLOSED;
            }
        }

        if (closed == null && theta >= climbMax) {
            closed = !explain ? CLOSED : String.format(java.util.Locale.ROOT,
                    "grade %.1f deg reaches the %.1f deg limit on %s",
                    Math.toDegrees(theta), Math.toDegrees(climbMax), surface.configName());
        }
        if (closed == null && phi >= tip) {
            closed = !explain ? CLOSED : String.format(java.util.Locale.ROOT,
                    "cross-slope %.1f deg reaches the tipping angle %.1f deg",
                    Math.toDegrees(phi), Math.toDegrees(tip));
        }
        double minP = s.minEdgeProbability();
        if (closed == null && (ps < minP || pb < minP)) {
            closed = !explain ? CLOSED : String.format(java.util.Locale.ROOT,
                    "success probability below %.2f (slope %.3f, bearing %.3f)",
                    minP, ps, pb);
        }
        if (closed == null && exposure.noGo(e)) {
            closed = "inside a no-go zone";
        }
        if (closed == null && rules != null && rules.verdict(e) == RuleVerdicts.CLOSED) {
            closed = explain ? rules.explain(e) : CLOSED;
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
