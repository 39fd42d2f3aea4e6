//! The JSON Schemas of every channel a run recording holds: Foxglove's well-known message types
//! (named as Foxglove expects, so its 3D panel and log panel understand them) and the project's
//! own channels. Written from Foxglove's published field lists; `ci/validate_run.py` validates
//! every recorded message against these.

use serde_json::{Value, json};

fn number() -> Value {
    json!({ "type": "number" })
}

fn vector3(title: &str) -> Value {
    json!({
        "title": title,
        "type": "object",
        "properties": { "x": number(), "y": number(), "z": number() },
        "required": ["x", "y", "z"]
    })
}

fn quaternion() -> Value {
    json!({
        "title": "foxglove.Quaternion",
        "type": "object",
        "properties": { "x": number(), "y": number(), "z": number(), "w": number() },
        "required": ["x", "y", "z", "w"]
    })
}

fn pose() -> Value {
    json!({
        "title": "foxglove.Pose",
        "type": "object",
        "properties": { "position": vector3("foxglove.Vector3"), "orientation": quaternion() },
        "required": ["position", "orientation"]
    })
}

fn color() -> Value {
    let unit = json!({ "type": "number", "minimum": 0, "maximum": 1 });
    json!({
        "title": "foxglove.Color",
        "type": "object",
        "properties": { "r": unit, "g": unit, "b": unit, "a": unit },
        "required": ["r", "g", "b", "a"]
    })
}

fn time(title: &str) -> Value {
    json!({
        "title": title,
        "type": "object",
        "properties": {
            "sec": { "type": "integer", "minimum": 0 },
            "nsec": { "type": "integer", "minimum": 0, "maximum": 999_999_999 }
        },
        "required": ["sec", "nsec"]
    })
}

fn object(title: &str, properties: Value) -> Value {
    let required: Vec<String> =
        properties.as_object().map(|p| p.keys().cloned().collect()).unwrap_or_default();
    json!({ "title": title, "type": "object", "properties": properties, "required": required })
}

fn array(items: Value) -> Value {
    json!({ "type": "array", "items": items })
}

fn string() -> Value {
    json!({ "type": "string" })
}

fn frame_transform() -> Value {
    object(
        "foxglove.FrameTransform",
        json!({
            "timestamp": time("time"),
            "parent_frame_id": string(),
            "child_frame_id": string(),
            "translation": vector3("foxglove.Vector3"),
            "rotation": quaternion()
        }),
    )
}

/// `foxglove.FrameTransforms`: several transforms at once.
pub fn frame_transforms() -> Value {
    object("foxglove.FrameTransforms", json!({ "transforms": array(frame_transform()) }))
}

/// `foxglove.SceneUpdate` with the primitives a run uses (cubes, cylinders, lines, arrows, texts,
/// spheres); the others are empty arrays.
pub fn scene_update() -> Value {
    let cube = object(
        "foxglove.CubePrimitive",
        json!({ "pose": pose(), "size": vector3("foxglove.Vector3"), "color": color() }),
    );
    let sphere = object(
        "foxglove.SpherePrimitive",
        json!({ "pose": pose(), "size": vector3("foxglove.Vector3"), "color": color() }),
    );
    let cylinder = object(
        "foxglove.CylinderPrimitive",
        json!({
            "pose": pose(), "size": vector3("foxglove.Vector3"),
            "bottom_scale": number(), "top_scale": number(), "color": color()
        }),
    );
    let line = object(
        "foxglove.LinePrimitive",
        json!({
            "type": { "type": "integer", "enum": [0, 1, 2] },
            "pose": pose(),
            "thickness": { "type": "number", "minimum": 0 },
            "scale_invariant": { "type": "boolean" },
            "points": array(vector3("foxglove.Point3")),
            "color": color(),
            "colors": array(color()),
            "indices": array(json!({ "type": "integer", "minimum": 0 }))
        }),
    );
    let arrow = object(
        "foxglove.ArrowPrimitive",
        json!({
            "pose": pose(), "shaft_length": number(), "shaft_diameter": number(),
            "head_length": number(), "head_diameter": number(), "color": color()
        }),
    );
    let text = object(
        "foxglove.TextPrimitive",
        json!({
            "pose": pose(), "billboard": { "type": "boolean" }, "font_size": number(),
            "scale_invariant": { "type": "boolean" }, "color": color(), "text": string()
        }),
    );
    let key_value = object("foxglove.KeyValuePair", json!({ "key": string(), "value": string() }));
    let entity = object(
        "foxglove.SceneEntity",
        json!({
            "timestamp": time("time"),
            "frame_id": string(),
            "id": string(),
            "lifetime": time("duration"),
            "frame_locked": { "type": "boolean" },
            "metadata": array(key_value),
            "arrows": array(arrow),
            "cubes": array(cube),
            "spheres": array(sphere),
            "cylinders": array(cylinder),
            "lines": array(line),
            "triangles": array(json!({ "type": "object" })),
            "texts": array(text),
            "models": array(json!({ "type": "object" }))
        }),
    );
    let deletion = object(
        "foxglove.SceneEntityDeletion",
        json!({
            "timestamp": time("time"),
            "type": { "type": "integer", "enum": [0, 1] },
            "id": string()
        }),
    );
    object(
        "foxglove.SceneUpdate",
        json!({ "deletions": array(deletion), "entities": array(entity) }),
    )
}

/// `foxglove.Log`: level 1 debug, 2 info, 3 warning, 4 error, 5 fatal.
pub fn log() -> Value {
    object(
        "foxglove.Log",
        json!({
            "timestamp": time("time"),
            "level": { "type": "integer", "enum": [0, 1, 2, 3, 4, 5] },
            "message": string(),
            "name": string(),
            "file": string(),
            "line": { "type": "integer", "minimum": 0 }
        }),
    )
}

/// `is2l.Facts`: the ground facts observed, whenever they change.
pub fn facts() -> Value {
    object("is2l.Facts", json!({ "timestamp": time("time"), "facts": array(string()) }))
}

/// `is2l.Plan`: a plan, with why it was made (`initial` or the replan's cause).
pub fn plan() -> Value {
    object(
        "is2l.Plan",
        json!({ "timestamp": time("time"), "cause": string(), "plan": array(string()) }),
    )
}

/// `is2l.Movement`: one movement the executor commanded.
pub fn movement() -> Value {
    object(
        "is2l.Movement",
        json!({
            "timestamp": time("time"),
            "action": string(),
            "network": {
                "type": "string",
                "enum": ["coarse", "fine", "wait", "start-pose", "rim-guard"]
            },
            "fallback": { "type": "boolean" },
            "displacement": vector3("is2l.Vector3"),
            "openness": { "type": "number", "minimum": 0, "maximum": 100 }
        }),
    )
}

/// `is2l.Perturbation`: one perturbation the world applied.
pub fn perturbation() -> Value {
    let point = json!({
        "type": ["array", "null"], "items": number(), "minItems": 3, "maxItems": 3
    });
    object(
        "is2l.Perturbation",
        json!({
            "timestamp": time("time"),
            "description": string(),
            "target": { "type": ["string", "null"] },
            "from": point,
            "to": point
        }),
    )
}

/// `is2l.Action`: how one plan step ended.
pub fn action() -> Value {
    object(
        "is2l.Action",
        json!({
            "timestamp": time("time"),
            "name": string(),
            "outcome": {
                "type": "string",
                "enum": ["done", "stalled", "timed-out", "precondition-failed", "interrupted"]
            },
            "steps": { "type": "integer", "minimum": 0 },
            "sim_time": { "type": "number", "minimum": 0 },
            "reason": { "type": ["string", "null"] },
            "movements": { "type": "integer", "minimum": 0 },
            "fallback_movements": { "type": "integer", "minimum": 0 }
        }),
    )
}
