//! The diffeomorphic dynamical system of Perrin & Schlehuber-Caissier 2016 (being built).
