//! Non-dominated sorting (ENS-BS) and crowding distance.
//!
//! ENS — Efficient Non-dominated Sort — X. Zhang, Y. Tian, R. Cheng, Y. Jin, "An efficient
//! approach to nondominated sorting for evolutionary multiobjective optimization", IEEE TEVC
//! 19(2), 2015. Points are sorted lexicographically, so a point can only be dominated by points
//! before it; each point is then placed in the first front that holds no point dominating it.
//! "Dominated by some member of front k" is monotone in k (a dominator in front k+1 is itself
//! dominated by front k, and dominance is transitive), so the front is found by binary search
//! (ENS-BS). Inside a front the members are checked newest first, as in the paper.
//! Cost O(M·N·log N) for the sort plus, in practice, far fewer than the O(M·N²) comparisons of
//! Deb's fast non-dominated sort. Identical points share a front.

use std::cmp::Ordering;

/// True when `a` Pareto-dominates `b` (minimisation): a ≤ b everywhere and a < b somewhere.
#[inline]
pub fn dominates(a: &[f64], b: &[f64]) -> bool {
    let mut strict = false;
    for (x, y) in a.iter().zip(b) {
        if x > y {
            return false;
        }
        if x < y {
            strict = true;
        }
    }
    strict
}

/// Lexicographic total order on finite objective vectors, ties broken by index (deterministic).
fn lex(points: &[&[f64]], i: usize, j: usize) -> Ordering {
    for (x, y) in points[i].iter().zip(points[j]) {
        match x.partial_cmp(y).unwrap_or(Ordering::Equal) {
            Ordering::Equal => continue,
            o => return o,
        }
    }
    i.cmp(&j)
}

/// Fronts of finite points (indices into `points`), best first; members in lexicographic order.
pub fn non_dominated_fronts(points: &[&[f64]]) -> Vec<Vec<usize>> {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&i, &j| lex(points, i, j));
    let mut fronts: Vec<Vec<usize>> = Vec::new();
    for &p in &order {
        let dominated_by = |front: &Vec<usize>| front.iter().rev().any(|&q| dominates(points[q], points[p]));
        // Binary search for the first front that holds no dominator of p.
        let (mut lo, mut hi) = (0usize, fronts.len());
        while lo < hi {
            let mid = (lo + hi) / 2;
            if dominated_by(&fronts[mid]) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        if lo == fronts.len() {
            fronts.push(vec![p]);
        } else {
            fronts[lo].push(p);
        }
    }
    fronts
}

/// Rank (front index, 0 = non-dominated) of every point.
pub fn ranks(points: &[&[f64]]) -> Vec<usize> {
    let mut r = vec![0; points.len()];
    for (k, f) in non_dominated_fronts(points).iter().enumerate() {
        for &i in f {
            r[i] = k;
        }
    }
    r
}

/// Crowding distance (Deb et al. 2002, NSGA-II): for each objective, sort the front, give the two
/// extremes +∞ and every other member (f_next − f_prev)/(f_max − f_min); sum over objectives.
/// An objective with zero range contributes nothing. Ties are sorted by index (deterministic).
pub fn crowding_distance(points: &[&[f64]]) -> Vec<f64> {
    let n = points.len();
    let mut d = vec![0.0; n];
    if n <= 2 {
        return vec![f64::INFINITY; n];
    }
    let m = points[0].len();
    let mut idx: Vec<usize> = (0..n).collect();
    for k in 0..m {
        idx.sort_by(|&a, &b| points[a][k].partial_cmp(&points[b][k]).unwrap_or(Ordering::Equal).then(a.cmp(&b)));
        let (lo, hi) = (points[idx[0]][k], points[idx[n - 1]][k]);
        d[idx[0]] = f64::INFINITY;
        d[idx[n - 1]] = f64::INFINITY;
        let range = hi - lo;
        if range <= 0.0 {
            continue;
        }
        for w in 1..n - 1 {
            d[idx[w]] += (points[idx[w + 1]][k] - points[idx[w - 1]][k]) / range;
        }
    }
    d
}

/// Reduces `members` (indices into `points`) to `keep` of them by removing, one at a time, the
/// member with the smallest crowding distance and recomputing the distances after each removal
/// (RM-MEDA's selection, Zhang, Zhou & Jin 2008, section III-D). Ties go to the larger index.
///
/// Recomputation is incremental: per objective the members form a sorted doubly linked list,
/// removing an interior member changes only its two neighbours' distances; removing an extreme
/// changes that objective's range, so then everything is recomputed from scratch.
pub fn reduce_by_crowding(points: &[&[f64]], members: &[usize], keep: usize) -> Vec<usize> {
    let mut alive: Vec<usize> = members.to_vec();
    while alive.len() > keep {
        let sub: Vec<&[f64]> = alive.iter().map(|&i| points[i]).collect();
        let mut state = LinkedCrowding::new(&sub);
        let mut removed = vec![false; alive.len()];
        let mut left = alive.len();
        let mut full_recompute = false;
        while left > keep {
            let victim = state.argmin(&removed);
            removed[victim] = true;
            left -= 1;
            if !state.remove(victim) {
                full_recompute = true;
                break;
            }
        }
        alive = alive.iter().zip(&removed).filter(|(_, &r)| !r).map(|(&i, _)| i).collect();
        if !full_recompute {
            break;
        }
    }
    alive
}

/// Crowding distances with per-objective linked lists for O(M) interior removals.
struct LinkedCrowding<'a> {
    pts: &'a [&'a [f64]],
    /// prev/next per objective: `links[k][i] = (prev, next)`, `usize::MAX` = none.
    links: Vec<Vec<(usize, usize)>>,
    range: Vec<f64>,
    dist: Vec<f64>,
}

const NONE: usize = usize::MAX;

impl<'a> LinkedCrowding<'a> {
    fn new(pts: &'a [&'a [f64]]) -> Self {
        let n = pts.len();
        let m = if n > 0 { pts[0].len() } else { 0 };
        let dist = crowding_distance(pts);
        let mut links = Vec::with_capacity(m);
        let mut range = Vec::with_capacity(m);
        let mut idx: Vec<usize> = (0..n).collect();
        for k in 0..m {
            idx.sort_by(|&a, &b| pts[a][k].partial_cmp(&pts[b][k]).unwrap_or(Ordering::Equal).then(a.cmp(&b)));
            let mut l = vec![(NONE, NONE); n];
            for w in 0..n {
                let prev = if w > 0 { idx[w - 1] } else { NONE };
                let next = if w + 1 < n { idx[w + 1] } else { NONE };
                l[idx[w]] = (prev, next);
            }
            range.push(if n > 0 { pts[idx[n - 1]][k] - pts[idx[0]][k] } else { 0.0 });
            links.push(l);
        }
        Self { pts, links, range, dist }
    }

    /// Index of the smallest distance among the living (ties → larger index, deterministic).
    fn argmin(&self, removed: &[bool]) -> usize {
        let mut best = NONE;
        for i in 0..self.dist.len() {
            if !removed[i] && (best == NONE || self.dist[i] <= self.dist[best]) {
                best = i;
            }
        }
        best
    }

    /// Unlinks `i`; returns false when `i` was an extreme of some objective (range changed:
    /// the caller must recompute from scratch). The neighbours' distances are recomputed in full,
    /// in the same summation order as [`crowding_distance`], so the values are bit-identical to a
    /// from-scratch recomputation.
    fn remove(&mut self, i: usize) -> bool {
        if self.links.iter().any(|l| l[i].0 == NONE || l[i].1 == NONE) {
            return false;
        }
        let mut touched = Vec::with_capacity(2 * self.links.len());
        for l in self.links.iter_mut() {
            let (p, nx) = l[i];
            l[p].1 = nx;
            l[nx].0 = p;
            touched.push(p);
            touched.push(nx);
        }
        for j in touched {
            self.dist[j] = self.distance_of(j);
        }
        true
    }

    fn distance_of(&self, j: usize) -> f64 {
        let mut d = 0.0;
        for (k, l) in self.links.iter().enumerate() {
            let (p, nx) = l[j];
            if p == NONE || nx == NONE {
                return f64::INFINITY;
            }
            if self.range[k] > 0.0 {
                d += (self.pts[nx][k] - self.pts[p][k]) / self.range[k];
            }
        }
        d
    }
}

#[cfg(test)]
mod tests;
