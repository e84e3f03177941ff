package org.robustroute.graph;

import java.util.Arrays;

/**
 * The off-road terrain grid of a merged graph, stored per cell instead of as edge records (DESIGN.md "The
 * graph", region scale). A {@link Graph} holding one generates the terrain nodes and edges from it on the fly.
 * <p>
 * The grid lies in the merge's local metric frame: cell {@code c = j * nx + i} (column i eastwards, row j
 * northwards) is at longitude {@code minLon + i * spacingM / kx} and latitude {@code minLat + j * spacingM / ky},
 * kx and ky being metres per degree. A cell is a node when {@link #isPresent present} (buildable class and a
 * height). Each undirected terrain edge belongs to the cell it leaves in a <em>forward</em> direction (an offset
 * of {@link #FORWARD_8} or {@link #FORWARD_16}); per cell and forward direction the grid keeps whether the
 * full-resolution check accepted the edge, whether it crosses water, the most restrictive land class crossed and
 * the largest cross-slope sampled. Length and grade follow from the cells: the length is that of the forward
 * edge of the cell's row (rows differ by latitude), the grade is the height difference over it.
 * <p>
 * A cell has {@code 2F} edge slots, F forward directions and F backward ones (slot {@code F + f} runs against
 * forward direction f and belongs to the neighbour it leads to). Instances are filled once by the merge, then
 * only read; they are safe to share between threads after that.
 */
public final class TerrainCells {
    /** Forward offsets {di, dj} of the 8-neighbour grid. */
    public static final int[][] FORWARD_8 = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    /** Forward offsets {di, dj} of the 16-neighbour grid (knight moves added). */
    public static final int[][] FORWARD_16 = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}, {2, 1}, {1, 2}, {-1, 2}, {-2, 1}};

    /** No grid: empty arrays, for writing a graph without one. */
    static final TerrainCells NONE = new TerrainCells(0, 0, 8, 0, 0, 1, 1, 1, new float[0], new long[0], new byte[0],
            new byte[0], new byte[0], new float[0]);

    /** WGS84 semi-major axis, metres, and first eccentricity squared. */
    private static final double WGS84_A = 6_378_137.0;
    private static final double WGS84_E2 = 6.69437999014e-3;

    final int nx;
    final int ny;
    final int neighbours;
    /** Forward directions F (neighbours / 2) and slots per cell S = 2F. */
    final int forward;
    final int slots;
    /** log2 and mask of the slots (8 or 16): edge ids split into cell and slot by shifts, not divisions. */
    final int shift;
    final int mask;
    final double minLon;
    final double minLat;
    final double spacingM;
    final double kx;
    final double ky;
    /** Height per cell, metres; NaN where the graph has no elevation. */
    final float[] height;
    /** One bit per cell: the cell is a node. */
    final long[] present;
    /** Per cell, bit f: the forward edge f passed the full-resolution check. */
    final byte[] accepted;
    /** Per cell, bit f: the forward edge f crosses water. */
    final byte[] water;
    /** Per cell and forward direction ({@code c * F + f}): the most restrictive land class crossed. */
    final byte[] edgeClass;
    /** Per cell and forward direction: the largest cross-slope sampled, rise over run; NaN when unknown. */
    final float[] edgeCross;

    // derived, not stored in the file
    final int[] di;
    final int[] dj;
    /** Cell index difference of each slot's target. */
    final int[] delta;
    /** Length of forward edge f leaving row j, at {@code j * F + f}, metres. */
    private final double[] rowLength;
    /** Slots in the order out-edges are listed: backward ones by owner cell, then forward ones. */
    final int[] outOrder;
    /** Slots in the order in-edges are listed: by the neighbour cell the edge comes from. */
    final int[] inOrder;

    TerrainCells(int nx, int ny, int neighbours, double minLon, double minLat, double spacingM, double kx, double ky,
                 float[] height, long[] present, byte[] accepted, byte[] water, byte[] edgeClass, float[] edgeCross) {
        if (neighbours != 8 && neighbours != 16) {
            throw new IllegalArgumentException("neighbours must be 8 or 16, not " + neighbours);
        }
        this.nx = nx;
        this.ny = ny;
        this.neighbours = neighbours;
        this.forward = neighbours / 2;
        this.slots = neighbours;
        this.shift = Integer.numberOfTrailingZeros(neighbours);
        this.mask = neighbours - 1;
        this.minLon = minLon;
        this.minLat = minLat;
        this.spacingM = spacingM;
        this.kx = kx;
        this.ky = ky;
        this.height = height;
        this.present = present;
        this.accepted = accepted;
        this.water = water;
        this.edgeClass = edgeClass;
        this.edgeCross = edgeCross;
        int[][] fwd = neighbours == 16 ? FORWARD_16 : FORWARD_8;
        di = new int[slots];
        dj = new int[slots];
        delta = new int[slots];
        for (int f = 0; f < forward; f++) {
            di[f] = fwd[f][0];
            dj[f] = fwd[f][1];
            di[f + forward] = -fwd[f][0];
            dj[f + forward] = -fwd[f][1];
        }
        for (int s = 0; s < slots; s++) {
            delta[s] = dj[s] * nx + di[s];
        }
        rowLength = new double[ny * forward];
        for (int j = 0; j < ny; j++) {
            for (int f = 0; f < forward; f++) {
                rowLength[j * forward + f] = shortDistance(lat(j), lon(0), lat(j + dj[f]), lon(di[f]));
            }
        }
        // the order a graph of edge records had: edges were added cell by cell, each with its forward neighbours,
        // and kept in that order per source; so a cell first lists the edges back to the cells that own them
        Integer[] back = new Integer[forward];
        for (int f = 0; f < forward; f++) {
            back[f] = f + forward;
        }
        Arrays.sort(back, (a, b) -> Integer.compare(delta[a], delta[b]));
        outOrder = new int[slots];
        for (int f = 0; f < forward; f++) {
            outOrder[f] = back[f];
            outOrder[forward + f] = f;
        }
        Integer[] in = new Integer[slots];
        for (int s = 0; s < slots; s++) {
            in[s] = s;
        }
        Arrays.sort(in, (a, b) -> Integer.compare(delta[a], delta[b]));
        inOrder = new int[slots];
        for (int s = 0; s < slots; s++) {
            inOrder[s] = in[s];
        }
    }

    /**
     * An empty grid to be filled with {@link #setNode} and {@link #acceptEdge}.
     *
     * @param neighbours 8 or 16
     * @param minLon     longitude of column 0, degrees
     * @param minLat     latitude of row 0, degrees
     * @param spacingM   grid spacing, metres
     * @param kx         metres per degree of longitude of the grid's frame
     * @param ky         metres per degree of latitude of the grid's frame
     */
    public static TerrainCells create(int nx, int ny, int neighbours, double minLon, double minLat, double spacingM,
                                      double kx, double ky) {
        long n = (long) nx * ny;
        if (nx < 1 || ny < 1 || n * neighbours >= Integer.MAX_VALUE / 2) {
            throw new IllegalArgumentException("grid of " + nx + " x " + ny + " cells is empty or too large");
        }
        int cells = (int) n;
        float[] z = new float[cells];
        Arrays.fill(z, Float.NaN);
        int f = neighbours / 2;
        float[] cross = new float[cells * f];
        Arrays.fill(cross, Float.NaN);
        return new TerrainCells(nx, ny, neighbours, minLon, minLat, spacingM, kx, ky, z, new long[(cells + 63) >>> 6],
                new byte[cells], new byte[cells], new byte[cells * f], cross);
    }

    /** Makes the cell a node of the given height (metres; NaN without elevation). */
    public void setNode(int cell, float heightM) {
        height[cell] = heightM;
        present[cell >>> 6] |= 1L << cell;
    }

    /**
     * Records that forward edge f of the cell (and its reverse) passed the check; both cells must be nodes.
     *
     * @param crossSlope the largest cross-slope sampled along it, rise over run
     */
    public void acceptEdge(int cell, int f, int landClass, boolean crossesWater, float crossSlope) {
        int target = cell + delta[f];
        if (!isPresent(cell) || !isPresent(target)) {
            throw new IllegalArgumentException("edge " + f + " of cell " + cell + " joins a cell that is no node");
        }
        accepted[cell] |= (byte) (1 << f);
        if (crossesWater) {
            water[cell] |= (byte) (1 << f);
        }
        edgeClass[cell * forward + f] = (byte) landClass;
        edgeCross[cell * forward + f] = crossSlope;
    }

    /** @return columns of the grid */
    public int nx() {
        return nx;
    }

    /** @return rows of the grid */
    public int ny() {
        return ny;
    }

    /** @return 8 or 16 */
    public int neighbours() {
        return neighbours;
    }

    /** @return grid positions, nodes or not */
    public int cellCount() {
        return height.length;
    }

    /** @return true when the cell is a node */
    public boolean isPresent(int cell) {
        return (present[cell >>> 6] & 1L << cell) != 0;
    }

    /** @return the cell's node id in a graph whose explicit nodes number {@code explicitNodes}, or -1 */
    public int nodeOf(int cell, int explicitNodes) {
        return isPresent(cell) ? explicitNodes + cell : -1;
    }

    /** @return latitude of row j, degrees */
    public double lat(int j) {
        return minLat + j * spacingM / ky;
    }

    /** @return longitude of column i, degrees */
    public double lon(int i) {
        return minLon + i * spacingM / kx;
    }

    /** @return length of forward edge f leaving a cell of row j, metres */
    public double forwardLength(int j, int f) {
        return rowLength[j * forward + f];
    }

    /** @return number of cells that are nodes */
    public int presentCount() {
        int c = 0;
        for (long w : present) {
            c += Long.bitCount(w);
        }
        return c;
    }

    /** @return number of accepted undirected edges */
    public long acceptedCount() {
        long c = 0;
        for (byte b : accepted) {
            c += Integer.bitCount(b & 0xFF);
        }
        return c;
    }

    /** @return bytes the per-cell arrays take in memory and in the graph file */
    public long bytes() {
        return 4L * height.length + 8L * present.length + accepted.length + water.length + edgeClass.length
                + 4L * edgeCross.length;
    }

    /** @return latitude of the cell, degrees */
    double cellLat(int cell) {
        return lat(cell / nx);
    }

    /** @return longitude of the cell, degrees */
    double cellLon(int cell) {
        return lon(cell % nx);
    }

    /** @return {minLon, minLat, maxLon, maxLat} of the cells that are nodes, degrees; null when none is */
    double[] presentBox() {
        int minI = Integer.MAX_VALUE;
        int maxI = -1;
        int minJ = Integer.MAX_VALUE;
        int maxJ = -1;
        // per row only the first and last node: in a mostly passable grid that is a step or two from each end
        for (int j = 0; j < ny; j++) {
            int first = 0;
            while (first < nx && !isPresent(j * nx + first)) {
                first++;
            }
            if (first == nx) {
                continue;
            }
            int last = nx - 1;
            while (!isPresent(j * nx + last)) {
                last--;
            }
            minI = Math.min(minI, first);
            maxI = Math.max(maxI, last);
            minJ = Math.min(minJ, j);
            maxJ = j;
        }
        return maxI < 0 ? null : new double[]{lon(minI), lat(minJ), lon(maxI), lat(maxJ)};
    }

    /**
     * Writes the edge ids of the cell's slots that hold an edge, in {@link #outOrder}.
     *
     * @param first the edge id of the cell's slot 0
     * @return how many were written
     */
    int outSlots(int cell, int first, int[] buf) {
        if (!isPresent(cell)) {
            return 0;
        }
        int k = 0;
        int i = cell % nx;
        for (int s : outOrder) {
            if (s < forward) {
                if ((accepted[cell] & 1 << s) != 0) {
                    buf[k++] = first + s;
                }
            } else {
                int oi = i + di[s];
                int owner = cell + delta[s];
                if (oi >= 0 && oi < nx && owner >= 0 && (accepted[owner] & 1 << (s - forward)) != 0) {
                    buf[k++] = first + s;
                }
            }
        }
        return k;
    }

    /**
     * Appends the ids of the grid edges entering the cell, in {@link #inOrder}: for each slot of the cell that
     * holds an edge, the neighbour's opposite slot.
     *
     * @param explicitEdges the edge id of cell 0's slot 0
     * @param k             entries of buf already used
     * @return the entries of buf used after appending
     */
    int inSlots(int cell, int explicitEdges, int[] buf, int k) {
        if (!isPresent(cell)) {
            return k;
        }
        int i = cell % nx;
        for (int s : inOrder) {
            boolean has;
            if (s < forward) {
                has = (accepted[cell] & 1 << s) != 0;
            } else {
                int oi = i + di[s];
                int owner = cell + delta[s];
                has = oi >= 0 && oi < nx && owner >= 0 && (accepted[owner] & 1 << (s - forward)) != 0;
            }
            if (has) {
                int from = cell + delta[s];
                buf[k++] = explicitEdges + from * slots + (s < forward ? s + forward : s - forward);
            }
        }
        return k;
    }

    /** @return the length of the edge in slot {@code x % S} of cell {@code x / S}, metres */
    double slotLength(int x) {
        int s = (x & mask);
        int owner = owner((x >>> shift), s);
        return rowLength[owner / nx * forward + direction(s)];
    }

    /** @return the signed grade of the edge, rise over run; NaN without heights */
    float slotGrade(int x) {
        int cell = (x >>> shift);
        int s = (x & mask);
        int f = direction(s);
        int a = owner(cell, s);
        float za = height[a];
        float zb = height[a + delta[f]];
        if (!Float.isFinite(za) || !Float.isFinite(zb)) {
            return Float.NaN;
        }
        // as the edge records had it: the forward grade computed once, the backward its negation
        float g = (float) ((zb - za) / rowLength[a / nx * forward + f]);
        return s < forward ? g : -g;
    }

    /** @return the largest cross-slope sampled along the edge, rise over run */
    float slotCrossSlope(int x) {
        int s = (x & mask);
        return edgeCross[owner((x >>> shift), s) * forward + direction(s)];
    }

    /** @return the most restrictive land class the edge crosses */
    byte slotClass(int x) {
        int s = (x & mask);
        return edgeClass[owner((x >>> shift), s) * forward + direction(s)];
    }

    /** @return true when the edge crosses water */
    boolean slotWater(int x) {
        int s = (x & mask);
        return (water[owner((x >>> shift), s)] & 1 << direction(s)) != 0;
    }

    /** @return true when slot s of the cell holds an edge (the cell must be in the grid) */
    boolean hasSlot(int cell, int s) {
        if (s < forward) {
            return (accepted[cell] & 1 << s) != 0;
        }
        int f = s - forward;
        int i = cell % nx + di[s];
        int owner = cell + delta[s];
        return i >= 0 && i < nx && owner >= 0 && (accepted[owner] & 1 << f) != 0;
    }

    /** @return the cell owning the undirected edge of slot s (the cell itself for a forward slot) */
    int owner(int cell, int s) {
        return s < forward ? cell : cell + delta[s];
    }

    /** @return the forward direction of slot s */
    int direction(int s) {
        return s < forward ? s : s - forward;
    }

    /**
     * Ellipsoidal distance of a short segment (up to a few hundred metres), metres: the local meridian radius
     * M = a(1 - e^2) / W^3 and prime-vertical radius N = a / W, W = sqrt(1 - e^2 sin^2 phi), at the mid
     * latitude; it agrees with the geodesic to well below a millimetre at grid spacings, at a fraction of the cost.
     */
    public static double shortDistance(double lat1, double lon1, double lat2, double lon2) {
        double phi = Math.toRadians((lat1 + lat2) / 2);
        double sin = Math.sin(phi);
        double w2 = 1 - WGS84_E2 * sin * sin;
        double w = Math.sqrt(w2);
        double n = WGS84_A / w;
        double m = WGS84_A * (1 - WGS84_E2) / (w2 * w);
        double dy = m * Math.toRadians(lat2 - lat1);
        double dx = n * Math.cos(phi) * Math.toRadians(lon2 - lon1);
        return Math.sqrt(dx * dx + dy * dy);
    }
}
