//! Disjoint sets over `0..n` (union–find with path halving), each set named by its
//! smallest member: the scene's connected components, the runs of coincident nodes of
//! the swaths and the planes of coplanar silhouette edges all name a class by its first
//! element, so that the name does not depend on the order of the unions.

/// Disjoint sets over `0..n`, each named by its smallest member.
#[derive(Clone, Debug)]
pub(crate) struct DisjointSets {
    parent: Vec<usize>,
}

impl DisjointSets {
    /// `n` singletons.
    pub(crate) fn new(n: usize) -> DisjointSets {
        DisjointSets {
            parent: (0..n).collect(),
        }
    }

    /// The smallest member of the set of `x`.
    pub(crate) fn find(&mut self, mut x: usize) -> usize {
        while self.parent[x] != x {
            let up = self.parent[self.parent[x]];
            self.parent[x] = up;
            x = up;
        }
        x
    }

    /// Joins the sets of `a` and `b`.
    pub(crate) fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            self.parent[ra.max(rb)] = ra.min(rb);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::DisjointSets;

    #[test]
    fn a_set_is_named_by_its_smallest_member_whatever_the_order_of_the_unions() {
        let mut d = DisjointSets::new(6);
        d.union(5, 3);
        d.union(3, 4);
        d.union(4, 1);
        assert_eq!([1, 3, 4, 5].map(|x| d.find(x)), [1; 4]);
        assert_eq!([d.find(0), d.find(2)], [0, 2]);
    }
}
