//! Simulated table-top worlds (the paper's kitchen and mazes), their rules, perturbations and a
//! scripted demonstrator that records demonstrations for the skills.
