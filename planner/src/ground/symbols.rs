//! The grounder's symbol tables: objects, the object sets of types, predicates (with which of
//! them are fluent) and the problem's function values, each name given a dense `u32` id.

use std::collections::HashMap;

use crate::ast::{Domain, InitFact, Problem, TypeRef};
use crate::error::Error;

/// The objects of a type (or of an `either`), as a membership mask and as a list in id order.
#[derive(Debug, Clone)]
pub(super) struct ObjectSet {
    /// `mask[o]`: object `o` belongs to the set.
    pub(super) mask: Vec<bool>,
    /// The members, increasing.
    pub(super) members: Vec<u32>,
}

/// Names and their ids. Predicates are added as normalisation meets them (artificial ones too:
/// the goal fact and one "applicable" predicate per schema), so ids follow first use.
#[derive(Debug)]
pub(super) struct Symbols {
    /// Object names (lower case), by id: the domain's constants, then the problem's objects.
    pub(super) objects: Vec<String>,
    object_index: HashMap<String, u32>,
    /// The declared types of each object (several when a constant is declared again).
    object_types: Vec<Vec<String>>,
    /// Object sets by id.
    pub(super) object_sets: Vec<ObjectSet>,
    object_set_index: HashMap<Vec<String>, u32>,
    /// Predicate names by id.
    pub(super) predicate_names: Vec<String>,
    pub(super) predicate_index: HashMap<String, u32>,
    /// Arity of each predicate as declared (or first used).
    pub(super) predicate_arity: Vec<usize>,
    /// `fluent[p]`: some effect changes predicate `p` (else its atoms are static).
    pub(super) fluent: Vec<bool>,
    /// Values of the problem's `(= (f args) n)`, by function name and object ids.
    pub(super) function_values: HashMap<(String, Vec<u32>), u64>,
}

impl Symbols {
    /// The objects, declared predicates and function values of `domain` and `problem`.
    pub(super) fn new(domain: &Domain, problem: &Problem) -> Result<Self, Error> {
        let mut symbols = Symbols {
            objects: Vec::new(),
            object_index: HashMap::new(),
            object_types: Vec::new(),
            object_sets: Vec::new(),
            object_set_index: HashMap::new(),
            predicate_names: Vec::new(),
            predicate_index: HashMap::new(),
            predicate_arity: Vec::new(),
            fluent: Vec::new(),
            function_values: HashMap::new(),
        };
        for o in domain.constants.iter().chain(&problem.objects) {
            let name = o.name.to_lowercase();
            match symbols.object_index.get(&name) {
                Some(&i) => {
                    // Declared twice (a constant repeated as an object): merge its types.
                    for t in o.ty.names() {
                        if !symbols.object_types[i as usize].contains(t) {
                            symbols.object_types[i as usize].push(t.clone());
                        }
                    }
                }
                None => {
                    symbols.object_index.insert(name.clone(), symbols.objects.len() as u32);
                    symbols.objects.push(name);
                    symbols.object_types.push(o.ty.names().to_vec());
                }
            }
        }
        for p in &domain.predicates {
            symbols.predicate(&p.name, p.parameters.len());
        }
        for f in &problem.init {
            if let InitFact::Value { function, value } = f {
                let args = function
                    .terms
                    .iter()
                    .map(|t| symbols.object(t.name()))
                    .collect::<Result<Vec<_>, _>>()?;
                symbols.function_values.insert((function.function.clone(), args), *value);
            }
        }
        Ok(symbols)
    }

    /// The id of predicate `name`, added (not fluent) with `arity` when new.
    pub(super) fn predicate(&mut self, name: &str, arity: usize) -> u32 {
        if let Some(&p) = self.predicate_index.get(name) {
            return p;
        }
        let id = self.predicate_names.len() as u32;
        self.predicate_index.insert(name.to_owned(), id);
        self.predicate_names.push(name.to_owned());
        self.predicate_arity.push(arity);
        self.fluent.push(false);
        id
    }

    /// Whether predicate `p` is one of the grounder's own (an "applicable" predicate of a
    /// schema), which is neither a fact nor a reachable atom of the task.
    pub(super) fn is_internal(&self, p: usize) -> bool {
        self.predicate_names[p].starts_with('\u{0}')
    }

    /// The id of object `name` (case-insensitive).
    pub(super) fn object(&self, name: &str) -> Result<u32, Error> {
        self.object_index
            .get(&name.to_lowercase())
            .copied()
            .ok_or_else(|| Error::Grounding { message: format!("unknown object `{name}`") })
    }

    /// The names of objects `ids`.
    pub(super) fn object_names(&self, ids: &[u32]) -> Vec<String> {
        ids.iter().map(|&o| self.objects[o as usize].clone()).collect()
    }

    /// The id of the object set of `ty`, built on first use.
    pub(super) fn object_set(&mut self, domain: &Domain, ty: &TypeRef) -> u32 {
        let key: Vec<String> = ty.names().to_vec();
        if let Some(&t) = self.object_set_index.get(&key) {
            return t;
        }
        let mut mask = vec![false; self.objects.len()];
        let mut members = Vec::new();
        for (o, declared) in self.object_types.iter().enumerate() {
            let member = declared.iter().any(|d| key.iter().any(|sup| domain.is_subtype(d, sup)));
            if member {
                mask[o] = true;
                members.push(o as u32);
            }
        }
        let id = self.object_sets.len() as u32;
        self.object_sets.push(ObjectSet { mask, members });
        self.object_set_index.insert(key, id);
        id
    }
}
