//! A 256-bit two's-complement integer, just enough for exact determinant signs.

/// Number of 64-bit limbs.
const LIMBS: usize = 4;

/// A signed 256-bit integer (little-endian limbs, two's complement, wrapping).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub(crate) struct I256([u64; LIMBS]);

impl I256 {
    /// The exact product of two i128 values.
    pub(crate) fn mul(a: i128, b: i128) -> I256 {
        let negative = (a < 0) != (b < 0);
        let (ua, ub) = (a.unsigned_abs(), b.unsigned_abs());
        let a_parts = [ua as u64, (ua >> 64) as u64];
        let b_parts = [ub as u64, (ub >> 64) as u64];
        let mut limbs = [0u64; LIMBS];
        for (i, &x) in a_parts.iter().enumerate() {
            let mut carry = 0u128;
            for (j, &y) in b_parts.iter().enumerate() {
                let cur = limbs[i + j] as u128 + (x as u128) * (y as u128) + carry;
                limbs[i + j] = cur as u64;
                carry = cur >> 64;
            }
            let mut k = i + b_parts.len();
            while carry != 0 && k < LIMBS {
                let cur = limbs[k] as u128 + carry;
                limbs[k] = cur as u64;
                carry = cur >> 64;
                k += 1;
            }
        }
        let product = I256(limbs);
        if negative { product.neg() } else { product }
    }

    /// The two's-complement negation.
    pub(crate) fn neg(self) -> I256 {
        let mut out = [0u64; LIMBS];
        let mut carry = 1u128;
        for (o, &l) in out.iter_mut().zip(self.0.iter()) {
            let cur = (!l) as u128 + carry;
            *o = cur as u64;
            carry = cur >> 64;
        }
        I256(out)
    }

    /// The wrapping sum.
    pub(crate) fn add(self, other: I256) -> I256 {
        let mut out = [0u64; LIMBS];
        let mut carry = 0u128;
        for (k, o) in out.iter_mut().enumerate() {
            let cur = self.0[k] as u128 + other.0[k] as u128 + carry;
            *o = cur as u64;
            carry = cur >> 64;
        }
        I256(out)
    }

    /// The wrapping difference.
    pub(crate) fn sub(self, other: I256) -> I256 {
        self.add(other.neg())
    }

    /// −1, 0 or +1.
    pub(crate) fn signum(self) -> i32 {
        if self.0.iter().all(|&l| l == 0) {
            0
        } else if self.0[LIMBS - 1] >> 63 == 1 {
            -1
        } else {
            1
        }
    }
}

#[cfg(test)]
mod tests {
    use super::I256;

    #[test]
    fn products_and_signs() {
        let big = 1i128 << 120;
        let p = I256::mul(big, big);
        assert_eq!(p.signum(), 1);
        assert_eq!(p.sub(p).signum(), 0);
        assert_eq!(I256::mul(-big, big).signum(), -1);
        assert_eq!(I256::mul(-3, 5).add(I256::mul(3, 5)).signum(), 0);
        let q = I256::mul(big, big).sub(I256::mul(big - 1, big + 1));
        assert_eq!(q, I256::mul(1, 1));
    }
}
