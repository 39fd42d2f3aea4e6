//! Learned structure (paper Fig. 5): next_openness depends on `grasped` for a grasp skill, not
//! for a push skill.

use crate::common;

use common::{grasp_demos, push_demos};
use skills::{Skill, SkillConfig, network::NetworkKind, structure::Structure};

fn learned(demos: &[skills::Demonstration]) -> Skill {
    let config = SkillConfig::builder(OBJECT_NAME)
        .states(["grasped"])
        .structure(Structure::Learned)
        .build()
        .expect("config");
    Skill::learn(demos, &config).expect("learn")
}

const OBJECT_NAME: &str = "croissant";

#[test]
fn next_openness_depends_on_grasped_for_grasp_not_for_push() {
    let grasp = learned(&grasp_demos(3, 21));
    let push = learned(&push_demos(3, 22));
    for kind in [NetworkKind::Coarse, NetworkKind::Fine] {
        let g = grasp.network(kind).parents_of(3);
        let p = push.network(kind).parents_of(3);

        assert!(g.contains(&"grasped"), "{kind} grasp next_openness parents: {g:?}");
        assert!(!p.contains(&"grasped"), "{kind} push next_openness parents: {p:?}");
        // The movement direction depends on the relation state.
        for skill in [&grasp, &push] {
            let orien = skill.network(kind).parents_of(1);
            assert!(orien.contains(&"orientation"), "{orien:?}");
        }
    }
}

#[test]
fn fixed_structure_has_every_arc() {
    let config = SkillConfig::builder(OBJECT_NAME).states(["grasped"]).build().expect("config");
    let skill = Skill::learn(&push_demos(2, 5), &config).expect("learn");
    let network = skill.network(NetworkKind::Fine);
    for child in 0..4 {
        assert_eq!(
            network.parents_of(child),
            ["effect", "distance", "orientation", "inclination", "grasped"]
        );
    }
    let graph = network.graph();
    assert_eq!(graph.node_count(), 9);
    assert_eq!(graph.edge_count(), 20);
    assert!(!petgraph::algo::is_cyclic_directed(&graph));
}
