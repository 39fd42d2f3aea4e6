//! IS²L (Maestre et al. 2019): skills as Bayesian networks learned from demonstrations augmented
//! with a diffeomorphism-based vector field, inferring the next end-effector movement in a closed loop.

mod diffeomorphism;
