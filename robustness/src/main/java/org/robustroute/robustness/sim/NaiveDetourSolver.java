package org.robustroute.robustness.sim;

import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.Dijkstra;
import org.robustroute.graph.routing.SearchEnds;
import org.robustroute.graph.routing.SearchResult;

/**
 * The reference method: one plain Dijkstra per block over the whole blocked graph (the library's
 * {@link Dijkstra}, independent code from {@link FastDetourSolver}), so the fast method can be checked against it
 * and timed against it. One instance per thread.
 */
final class NaiveDetourSolver implements DetourSolver {
    private final CurrentBlock current;
    private final Dijkstra dijkstra;

    NaiveDetourSolver(Weighting base, Progress progress) {
        this.current = new CurrentBlock(base, progress);
        this.dijkstra = new Dijkstra(current);
    }

    @Override
    public Detour solve(RouteContext route, SearchEndpoints sources, SearchEndpoints targets,
                        BlockedWeighting blocked) {
        current.blocked = blocked;
        SearchResult r = dijkstra.search(new SearchEnds(sources.nodes(), sources.costs(), targets.nodes(),
                targets.costs()));
        current.blocked = null;
        if (!r.found() || !(r.weight() < Double.POSITIVE_INFINITY)) {
            return Detour.unreachable(r.visited());
        }
        return new Detour(r.weight(), r.edges(), r.sourceIndex(), r.targetIndex(), r.visited());
    }

    /**
     * The block being searched, swapped per search so one Dijkstra (and its work arrays) serves every block of the
     * thread; also the place where a long full search notices a cancel.
     */
    private static final class CurrentBlock implements Weighting {
        private static final int CANCEL_CHECK_MASK = (1 << 16) - 1;
        private final Weighting base;
        private final Progress progress;
        private BlockedWeighting blocked;
        private int calls;

        CurrentBlock(Weighting base, Progress progress) {
            this.base = base;
            this.progress = progress;
        }

        @Override
        public Graph graph() {
            return base.graph();
        }

        @Override
        public double weight(int edge) {
            if ((++calls & CANCEL_CHECK_MASK) == 0) {
                progress.checkCancelled();
            }
            return blocked.weight(edge);
        }

        @Override
        public double minWeightPerMetre() {
            return base.minWeightPerMetre();
        }

        @Override
        public String name() {
            return base.name() + "+blocked";
        }
    }
}
