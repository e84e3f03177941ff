package org.robustroute.terrain;

import crosby.binary.osmosis.OsmosisReader;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.function.Consumer;
import org.openstreetmap.osmosis.core.container.v0_6.EntityContainer;
import org.openstreetmap.osmosis.core.domain.v0_6.Entity;
import org.openstreetmap.osmosis.core.domain.v0_6.EntityType;
import org.openstreetmap.osmosis.core.domain.v0_6.Node;
import org.openstreetmap.osmosis.core.domain.v0_6.Relation;
import org.openstreetmap.osmosis.core.domain.v0_6.RelationMember;
import org.openstreetmap.osmosis.core.domain.v0_6.Tag;
import org.openstreetmap.osmosis.core.domain.v0_6.Way;
import org.openstreetmap.osmosis.core.domain.v0_6.WayNode;
import org.openstreetmap.osmosis.core.task.v0_6.RunnableSource;
import org.openstreetmap.osmosis.core.task.v0_6.Sink;
import org.openstreetmap.osmosis.xml.common.CompressionMethod;
import org.openstreetmap.osmosis.xml.v0_6.XmlReader;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Progress;
import org.robustroute.graph.config.ConfigFiles;
import org.robustroute.graph.config.ConfigNode;
import org.robustroute.graph.osm.OsmFormat;

/**
 * Derives a land-class grid (LAS codes) from an OSM file's landuse, natural, leisure, water, building and highway
 * features, with the mapping and burn order of {@code config/landcover.yaml}: the grid starts as the base class,
 * then each step burns its features in order, a later step overwriting an earlier one. Areas (closed ways and
 * multipolygon relations, filled by the even-odd rule over all their member ways so inner rings are holes) burn
 * the pixels whose centre lies inside, plus, with {@code all_touched}, every pixel their outline touches; lines
 * burn the pixels along them (every pixel touched with {@code all_touched}).
 * <p>
 * The grid is regular in longitude/latitude over the given area. Memory: one byte per pixel plus the matching
 * features' node coordinates.
 */
public final class OsmLandcover {
    /** Config file name inside the config directory. */
    public static final String FILE = "landcover.yaml";

    /** One burn step of the config. */
    record Step(int code, boolean area, boolean allTouched, Map<String, Set<String>> tags,
                Map<String, Set<String>> exclude) {
        boolean matches(Iterable<Tag> t) {
            boolean hit = false;
            for (Tag tag : t) {
                if (matchOne(exclude, tag)) {
                    return false;
                }
                hit |= matchOne(tags, tag);
            }
            return hit;
        }

        private static boolean matchOne(Map<String, Set<String>> m, Tag tag) {
            Set<String> values = m.get(tag.getKey());
            if (values == null) {
                return false;
            }
            return values.contains(tag.getValue()) || values.contains("*") && !tag.getValue().equals("no");
        }
    }

    private final double pixelM;
    private final int baseClass;
    private final List<Step> steps;

    private OsmLandcover(double pixelM, int baseClass, List<Step> steps) {
        this.pixelM = pixelM;
        this.baseClass = baseClass;
        this.steps = steps;
    }

    /** @return the default pixel size of the derived grid, metres */
    public double pixelM() {
        return pixelM;
    }

    /** Loads {@code landcover.yaml}. */
    public static OsmLandcover load(ConfigSource config) {
        ConfigNode n = ConfigFiles.open(config, FILE);
        n.allowOnly("pixel_m", "base_class", "steps");
        double pixel = n.number("pixel_m", 0.1, 1000, "m");
        int base = n.integer("base_class", 1, 255, "(LAS class code)");
        List<Step> steps = new ArrayList<>();
        for (ConfigNode s : n.children("steps")) {
            s.allowOnly("class", "geometry", "all_touched", "tags", "exclude");
            steps.add(new Step(s.integer("class", 1, 255, "(LAS class code)"), s.choice("geometry", "area", "line")
                    .equals("area"), s.flag("all_touched", false), tagMap(s.child("tags")),
                    s.has("exclude") ? tagMap(s.child("exclude")) : Map.of()));
        }
        return new OsmLandcover(pixel, base, List.copyOf(steps));
    }

    /** @return OSM key to the values that match ("*": any value but "no") */
    private static Map<String, Set<String>> tagMap(ConfigNode n) {
        Map<String, Set<String>> out = new HashMap<>();
        for (String key : n.keys()) {
            out.put(key, new HashSet<>(n.texts(key)));
        }
        return out;
    }

    /**
     * Reads the OSM file and burns the class grid.
     *
     * @param osm      OSM file (.osm, .osm.gz, .osm.bz2, .pbf)
     * @param area     the area to cover, degrees
     * @param pixel    pixel size, metres (at the area's centre latitude)
     * @param progress receives "landcover" progress
     * @return the classes, in memory
     */
    public ClassSource derive(Path osm, BBox area, double pixel, Progress progress) {
        Canvas c = burn(osm, area, pixel, progress);
        return Rasters.classesInMemory("classes derived from " + osm.getFileName(), c.codes, c.width, c.height,
                c.west, c.north, c.px, c.py);
    }

    /**
     * As {@link #derive}, but writes the classes to a GeoTIFF (EPSG:4326, uint8, tiled, Deflate) and returns
     * the classes read back from that file, so that the graph's metadata names the file and its checksum.
     *
     * @param tif the GeoTIFF to write (replaced atomically)
     */
    public ClassSource deriveAndWrite(Path osm, BBox area, double pixel, Path tif, Progress progress) {
        Canvas c = burn(osm, area, pixel, progress);
        new GeoTiffWriter(c.width, c.height, GeoTiffWriter.SampleType.UINT8)
                .georeference(4326, c.west, c.north, c.px, c.py).tiles(256)
                .write(tif, (x0, y0, w, h, out) -> {
                    for (int y = 0; y < h; y++) {
                        for (int x = 0; x < w; x++) {
                            out[y * w + x] = c.codes[(y0 + y) * c.width + x0 + x] & 0xFF;
                        }
                    }
                });
        return Rasters.openClasses(tif);
    }

    private Canvas burn(Path osm, BBox area, double pixel, Progress progress) {
        if (area == null || area.isEmpty()) {
            throw new DataException("no area to derive land classes for");
        }
        double lat0 = (area.minLat() + area.maxLat()) / 2;
        double pxLon = pixel / GeoMath.metresPerDegreeLon(lat0);
        double pxLat = pixel / GeoMath.metresPerDegreeLat();
        long w = (long) Math.ceil((area.maxLon() - area.minLon()) / pxLon);
        long h = (long) Math.ceil((area.maxLat() - area.minLat()) / pxLat);
        if (w * h > 400_000_000L) {
            throw new DataException(String.format(Locale.ROOT, "a class grid of %,d x %,d pixels is too large;"
                    + " use a larger pixel size (now %.1f m) or a smaller area", w, h, pixel));
        }
        Features f = read(osm, progress == null ? Progress.NONE : progress);
        Canvas c = new Canvas((int) Math.max(1, w), (int) Math.max(1, h), area.minLon(), area.maxLat(), pxLon,
                pxLat);
        Arrays.fill(c.codes, (byte) baseClass);
        for (int s = 0; s < steps.size(); s++) {
            Step step = steps.get(s);
            for (double[][] feature : f.byStep.get(s)) {
                if (step.area) {
                    c.fill(feature, (byte) step.code);
                    if (step.allTouched) {
                        for (double[] line : feature) {
                            c.line(line, (byte) step.code, true);
                        }
                    }
                } else {
                    for (double[] line : feature) {
                        c.line(line, (byte) step.code, step.allTouched);
                    }
                }
            }
        }
        return c;
    }

    // ---------------------------------------------------------------- reading

    /** Per step, the features: each a list of polylines, interleaved lon, lat. */
    private static final class Features {
        final List<List<double[][]>> byStep = new ArrayList<>();
    }

    private Features read(Path osm, Progress progress) {
        OsmFormat format = OsmFormat.detect(osm);
        // pass 1: multipolygon relations whose tags match an area step
        Map<Long, List<Long>> relWays = new HashMap<>();    // relation -> member ways
        Map<Long, Integer> relStep = new HashMap<>();
        List<long[]> relOrder = new ArrayList<>();
        run(osm, format, progress, "landcover relations", e -> {
            if (e instanceof Relation r) {
                boolean multi = false;
                for (Tag t : r.getTags()) {
                    multi |= t.getKey().equals("type") && t.getValue().equals("multipolygon");
                }
                if (!multi) {
                    return;
                }
                int s = firstStep(r.getTags(), true);
                if (s < 0) {
                    return;
                }
                List<Long> ways = new ArrayList<>();
                for (RelationMember m : r.getMembers()) {
                    if (m.getMemberType() == EntityType.Way) {
                        ways.add(m.getMemberId());
                    }
                }
                relWays.put(r.getId(), ways);
                relStep.put(r.getId(), s);
                relOrder.add(new long[]{r.getId()});
            }
        });
        Set<Long> memberWays = new HashSet<>();
        relWays.values().forEach(memberWays::addAll);
        // pass 2: ways (matching ones, and members of matching relations)
        Map<Long, long[]> wayNodes = new HashMap<>();
        List<long[]> matched = new ArrayList<>();      // {wayId, step}
        run(osm, format, progress, "landcover ways", e -> {
            if (e instanceof Way w) {
                List<WayNode> wn = w.getWayNodes();
                if (wn.size() < 2) {
                    return;
                }
                boolean closed = wn.size() >= 4 && wn.get(0).getNodeId() == wn.get(wn.size() - 1).getNodeId();
                boolean keep = memberWays.contains(w.getId());
                for (int s = 0; s < steps.size(); s++) {
                    Step st = steps.get(s);
                    if ((!st.area || closed) && st.matches(w.getTags())) {
                        matched.add(new long[]{w.getId(), s});
                        keep = true;
                    }
                }
                if (keep) {
                    long[] ids = new long[wn.size()];
                    for (int i = 0; i < ids.length; i++) {
                        ids[i] = wn.get(i).getNodeId();
                    }
                    wayNodes.put(w.getId(), ids);
                }
            }
        });
        // pass 3: coordinates of the nodes used
        long[] needed = wayNodes.values().stream().flatMapToLong(Arrays::stream).sorted().distinct().toArray();
        double[] lon = new double[needed.length];
        double[] lat = new double[needed.length];
        Arrays.fill(lon, Double.NaN);
        run(osm, format, progress, "landcover nodes", e -> {
            if (e instanceof Node n) {
                int i = Arrays.binarySearch(needed, n.getId());
                if (i >= 0) {
                    lon[i] = n.getLongitude();
                    lat[i] = n.getLatitude();
                }
            }
        });
        Features f = new Features();
        for (int s = 0; s < steps.size(); s++) {
            f.byStep.add(new ArrayList<>());
        }
        for (long[] m : matched) {
            double[] line = coords(wayNodes.get(m[0]), needed, lon, lat);
            if (line != null) {
                f.byStep.get((int) m[1]).add(new double[][]{line});
            }
        }
        for (long[] r : relOrder) {
            List<double[]> lines = new ArrayList<>();
            for (long way : relWays.get(r[0])) {
                long[] ids = wayNodes.get(way);
                double[] line = ids == null ? null : coords(ids, needed, lon, lat);
                if (line != null) {
                    lines.add(line);
                }
            }
            if (!lines.isEmpty()) {
                f.byStep.get(relStep.get(r[0])).add(lines.toArray(new double[0][]));
            }
        }
        return f;
    }

    private int firstStep(Iterable<Tag> tags, boolean area) {
        // a relation burns in the last matching area step, so that later steps win as for ways
        int found = -1;
        for (int s = 0; s < steps.size(); s++) {
            if (steps.get(s).area == area && steps.get(s).matches(tags)) {
                found = s;
            }
        }
        return found;
    }

    private static double[] coords(long[] ids, long[] needed, double[] lon, double[] lat) {
        double[] out = new double[2 * ids.length];
        int k = 0;
        for (long id : ids) {
            int i = Arrays.binarySearch(needed, id);
            if (i < 0 || Double.isNaN(lon[i])) {
                continue;   // a node missing from the extract: the way is drawn without it
            }
            out[k++] = lon[i];
            out[k++] = lat[i];
        }
        return k >= 4 ? Arrays.copyOf(out, k) : null;
    }

    private static void run(Path osm, OsmFormat format, Progress progress, String stage, Consumer<Entity> c) {
        RunnableSource source = switch (format) {
            case PBF -> new OsmosisReader(osm.toFile());
            case XML_GZIP -> new XmlReader(osm.toFile(), false, CompressionMethod.GZip);
            case XML_BZIP2 -> new XmlReader(osm.toFile(), false, CompressionMethod.BZip2);
            default -> new XmlReader(osm.toFile(), false, CompressionMethod.None);
        };
        long[] seen = {0};
        source.setSink(new Sink() {
            @Override
            public void process(EntityContainer container) {
                if (++seen[0] % 100_000 == 0) {
                    progress.checkCancelled();
                    progress.update(stage, seen[0], -1);
                }
                c.accept(container.getEntity());
            }

            @Override
            public void initialize(Map<String, Object> metaData) {
            }

            @Override
            public void complete() {
            }

            @Override
            public void close() {
            }
        });
        try {
            source.run();
        } catch (Progress.CancelledException e) {
            throw e;
        } catch (RuntimeException e) {
            throw new DataException("cannot read land cover from OSM file " + osm + " (" + format.description()
                    + "): " + e.getMessage(), e);
        }
        progress.update(stage, seen[0], seen[0]);
    }

    // ---------------------------------------------------------------- burning

    /** The class grid being burned; pixel (c, r) covers lon west + c*px .. +px, lat north - r*py .. -py. */
    static final class Canvas {
        final int width;
        final int height;
        final byte[] codes;
        final double west;
        final double north;
        final double px;
        final double py;

        Canvas(int width, int height, double west, double north, double px, double py) {
            this.width = width;
            this.height = height;
            this.codes = new byte[width * height];
            this.west = west;
            this.north = north;
            this.px = px;
            this.py = py;
        }

        /** Even-odd fill of pixel centres inside the rings formed by all the polylines. */
        void fill(double[][] lines, byte code) {
            double minLat = Double.MAX_VALUE;
            double maxLat = -Double.MAX_VALUE;
            for (double[] l : lines) {
                for (int i = 1; i < l.length; i += 2) {
                    minLat = Math.min(minLat, l[i]);
                    maxLat = Math.max(maxLat, l[i]);
                }
            }
            int r0 = Math.max(0, (int) Math.floor((north - maxLat) / py));
            int r1 = Math.min(height - 1, (int) Math.ceil((north - minLat) / py));
            double[] xs = new double[16];
            for (int r = r0; r <= r1; r++) {
                double y = north - (r + 0.5) * py;
                int n = 0;
                for (double[] l : lines) {
                    for (int i = 0; i + 3 < l.length; i += 2) {
                        double x1 = l[i];
                        double y1 = l[i + 1];
                        double x2 = l[i + 2];
                        double y2 = l[i + 3];
                        if ((y1 <= y && y < y2) || (y2 <= y && y < y1)) {
                            if (n == xs.length) {
                                xs = Arrays.copyOf(xs, n * 2);
                            }
                            xs[n++] = x1 + (y - y1) / (y2 - y1) * (x2 - x1);
                        }
                    }
                }
                if (n < 2) {
                    continue;
                }
                Arrays.sort(xs, 0, n);
                for (int k = 0; k + 1 < n; k += 2) {
                    // pixels whose centre x lies in [xs[k], xs[k+1])
                    int c0 = Math.max(0, (int) Math.ceil((xs[k] - west) / px - 0.5));
                    int c1 = Math.min(width - 1, (int) Math.ceil((xs[k + 1] - west) / px - 0.5) - 1);
                    for (int c = c0; c <= c1; c++) {
                        codes[r * width + c] = code;
                    }
                }
            }
        }

        /** Burns the pixels along a polyline: all it touches, or one per step along the major axis. */
        void line(double[] l, byte code, boolean allTouched) {
            for (int i = 0; i + 3 < l.length; i += 2) {
                double ax = (l[i] - west) / px;
                double ay = (north - l[i + 1]) / py;
                double bx = (l[i + 2] - west) / px;
                double by = (north - l[i + 3]) / py;
                if (allTouched) {
                    Supercover.walk(ax, ay, bx, by, (c, r) -> {
                        set(c, r, code);
                        return true;
                    });
                } else {
                    int n = (int) Math.ceil(Math.max(Math.abs(bx - ax), Math.abs(by - ay)));
                    for (int k = 0; k <= n; k++) {
                        double t = n == 0 ? 0 : (double) k / n;
                        set((int) Math.floor(ax + (bx - ax) * t), (int) Math.floor(ay + (by - ay) * t), code);
                    }
                }
            }
        }

        private void set(int c, int r, byte code) {
            if (c >= 0 && r >= 0 && c < width && r < height) {
                codes[r * width + c] = code;
            }
        }
    }
}
