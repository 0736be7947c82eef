//! Static analyses of the plant: static inverse, follower-load equilibrium, stability eigenvalues.
