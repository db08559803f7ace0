//! Graph algorithms on the step graph: order, cycles, closures, drawings.

use std::collections::BTreeSet;

/// Kahn's algorithm; among ready steps the earliest declared goes first, so the
/// order is deterministic and follows pipeline.yaml where it can. `deps[i]` are
/// the steps `i` consumes from. On a cycle, returns one cycle as a closed path
/// of step indices (`a → b → a`).
pub fn topological_order(deps: &[Vec<usize>]) -> Result<Vec<usize>, Vec<usize>> {
    let n = deps.len();
    let mut remaining: Vec<usize> = deps.iter().map(Vec::len).collect();
    let mut dependents = vec![Vec::new(); n];
    for (i, ds) in deps.iter().enumerate() {
        for &d in ds {
            dependents[d].push(i);
        }
    }
    let mut ready: BTreeSet<usize> = (0..n).filter(|&i| remaining[i] == 0).collect();
    let mut order = Vec::with_capacity(n);
    while let Some(i) = ready.pop_first() {
        order.push(i);
        for &j in &dependents[i] {
            remaining[j] -= 1;
            if remaining[j] == 0 {
                ready.insert(j);
            }
        }
    }
    if order.len() == n {
        Ok(order)
    } else {
        Err(find_cycle(deps, &remaining))
    }
}

/// Per step, the length of the longest path from it to the end of the graph,
/// weighting each step by its cost (`costs[i]`, e.g. its last run's seconds):
/// the step's own cost plus the largest such length among its consumers.
/// `order` is a topological order. Scheduling the ready step with the longest
/// path first starts the critical path as early as possible.
pub fn critical_path(deps: &[Vec<usize>], order: &[usize], costs: &[f64]) -> Vec<f64> {
    let mut length = costs.to_vec();
    for &i in order.iter().rev() {
        let through = length[i];
        for &d in &deps[i] {
            length[d] = length[d].max(costs[d] + through);
        }
    }
    length
}

/// A cycle among the steps left over by Kahn's algorithm (depth-first walk
/// along unsatisfied dependencies until a step repeats).
fn find_cycle(deps: &[Vec<usize>], remaining: &[usize]) -> Vec<usize> {
    let start = (0..deps.len())
        .find(|&i| remaining[i] > 0)
        .expect("a cycle exists");
    let mut path = vec![start];
    let mut current = start;
    loop {
        let next = *deps[current]
            .iter()
            .find(|&&d| remaining[d] > 0)
            .expect("a step in a cycle has an unresolved dependency");
        if let Some(pos) = path.iter().position(|&p| p == next) {
            let mut cycle: Vec<usize> = path[pos..].to_vec();
            cycle.reverse(); // producer → consumer order
            let first = (0..cycle.len())
                .min_by_key(|&k| cycle[k])
                .expect("non-empty");
            cycle.rotate_left(first); // start at the earliest declared step
            cycle.push(cycle[0]);
            return cycle;
        }
        path.push(next);
        current = next;
    }
}

/// Every step `targets` transitively depend on, including the targets.
pub fn upstream_closure(deps: &[Vec<usize>], targets: &[usize]) -> BTreeSet<usize> {
    let mut seen = BTreeSet::new();
    let mut stack = targets.to_vec();
    while let Some(i) = stack.pop() {
        if seen.insert(i) {
            stack.extend(&deps[i]);
        }
    }
    seen
}

/// Every step that transitively depends on `sources`, including the sources.
pub fn downstream_closure(deps: &[Vec<usize>], sources: &[usize]) -> BTreeSet<usize> {
    let mut seen: BTreeSet<usize> = sources.iter().copied().collect();
    let mut changed = true;
    while changed {
        changed = false;
        for (i, ds) in deps.iter().enumerate() {
            if !seen.contains(&i) && ds.iter().any(|d| seen.contains(d)) {
                seen.insert(i);
                changed = true;
            }
        }
    }
    seen
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn critical_path_sums_the_costliest_chain_below_each_step() {
        // 0 → 1 → 3 and 0 → 2 → 3, 4 alone; 2 is slow.
        let deps = vec![vec![], vec![0], vec![0], vec![1, 2], vec![]];
        let order = topological_order(&deps).unwrap();
        let costs = [1.0, 1.0, 10.0, 2.0, 5.0];
        let path = critical_path(&deps, &order, &costs);
        assert_eq!(path, vec![13.0, 3.0, 12.0, 2.0, 5.0]);
    }

    #[test]
    fn order_respects_dependencies_and_declaration() {
        // 0 ← 2, 1 ← 2, 3 independent, 2 ← 4
        let deps = vec![vec![], vec![], vec![0, 1], vec![], vec![2]];
        assert_eq!(topological_order(&deps).unwrap(), vec![0, 1, 2, 3, 4]);
        let deps = vec![vec![1], vec![], vec![0]];
        assert_eq!(topological_order(&deps).unwrap(), vec![1, 0, 2]);
    }

    #[test]
    fn cycle_is_reported_as_a_closed_path() {
        // 0 consumes 2, 1 consumes 0, 2 consumes 1; 3 consumes 2.
        let deps = vec![vec![2], vec![0], vec![1], vec![2]];
        let cycle = topological_order(&deps).unwrap_err();
        assert_eq!(cycle.first(), cycle.last());
        assert_eq!(cycle.len(), 4);
        for w in cycle.windows(2) {
            assert!(
                deps[w[1]].contains(&w[0]),
                "{:?} is not a dependency chain",
                cycle
            );
        }
    }

    #[test]
    fn closures() {
        let deps = vec![vec![], vec![0], vec![1], vec![0], vec![]];
        assert_eq!(upstream_closure(&deps, &[2]), [0, 1, 2].into());
        assert_eq!(downstream_closure(&deps, &[1]), [1, 2].into());
        assert_eq!(downstream_closure(&deps, &[0]), [0, 1, 2, 3].into());
    }
}
