//! Executes plans with IS²L skills: monitor (world -> facts), dispatch (plan step -> skill), the
//! perception-action loop, replanning, recording and plots.
