//! The Foxglove WebSocket protocol, server side, as published (foxglove/ws-protocol,
//! `docs/spec.md`): the JSON text messages the server sends and receives, and the binary frame
//! that carries a message to a subscription. Only what a viewer of a run needs: no client
//! publishing, parameters or services, which `serverInfo` says by listing no capabilities.

use serde::Deserialize;
use serde_json::json;

use crate::record::ChannelDef;

/// The subprotocols a viewer may ask for, the newer first: Foxglove's SDK servers speak
/// `foxglove.sdk.v1`, older viewers and clients `foxglove.websocket.v1`; the messages used
/// here are the same in both.
pub(crate) const SUBPROTOCOLS: [&str; 2] = ["foxglove.sdk.v1", "foxglove.websocket.v1"];

/// Opcode of a server's binary "message data" frame.
const MESSAGE_DATA: u8 = 0x01;

/// The subprotocol to answer a `Sec-WebSocket-Protocol` header with: the first of ours the
/// client offers, `None` when it offers none of them.
pub(crate) fn choose_subprotocol(offered: &str) -> Option<&'static str> {
    let offered: Vec<&str> = offered.split(',').map(str::trim).collect();
    SUBPROTOCOLS.into_iter().find(|p| offered.contains(p))
}

/// The first message to every client.
pub(crate) fn server_info(name: &str, session: &str) -> String {
    json!({
        "op": "serverInfo", "name": name, "capabilities": [], "supportedEncodings": [],
        "metadata": {}, "sessionId": session
    })
    .to_string()
}

/// The channel id of the `index`th channel: ids start at 1 (0 reads as "none" to some clients).
pub(crate) fn channel_id(index: usize) -> u32 {
    index as u32 + 1
}

/// Every channel of the run, with its JSON Schema as a string, as the protocol wants it.
pub(crate) fn advertise(channels: &[ChannelDef]) -> String {
    let list: Vec<_> = channels
        .iter()
        .enumerate()
        .map(|(i, c)| {
            json!({
                "id": channel_id(i), "topic": c.topic, "encoding": "json",
                "schemaName": c.schema_name, "schema": c.schema.to_string(),
                "schemaEncoding": "jsonschema"
            })
        })
        .collect();
    json!({ "op": "advertise", "channels": list }).to_string()
}

/// A status message shown by the viewer; level 0 info, 1 warning, 2 error.
pub(crate) fn status(level: u8, message: &str) -> String {
    json!({ "op": "status", "level": level, "message": message }).to_string()
}

/// The binary frame of one message to one subscription: opcode, subscription id and
/// timestamp (nanoseconds) little-endian, then the message's bytes.
pub(crate) fn message_data(subscription: u32, time_ns: u64, payload: &[u8]) -> Vec<u8> {
    let mut frame = Vec::with_capacity(13 + payload.len());
    frame.push(MESSAGE_DATA);
    frame.extend_from_slice(&subscription.to_le_bytes());
    frame.extend_from_slice(&time_ns.to_le_bytes());
    frame.extend_from_slice(payload);
    frame
}

/// A subscription a client asks for: its own id for it and the channel's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "camelCase")]
pub(crate) struct Subscription {
    pub id: u32,
    pub channel_id: u32,
}

/// What a client says, of what this server understands; anything else is answered with a
/// status saying it is not supported.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
#[serde(tag = "op", rename_all = "camelCase")]
pub(crate) enum ClientMessage {
    Subscribe {
        subscriptions: Vec<Subscription>,
    },
    Unsubscribe {
        #[serde(rename = "subscriptionIds")]
        subscription_ids: Vec<u32>,
    },
}

impl ClientMessage {
    /// The message in `text`, or why it is not one this server understands.
    pub(crate) fn parse(text: &str) -> Result<Self, String> {
        serde_json::from_str(text).map_err(|e| {
            let op = serde_json::from_str::<serde_json::Value>(text)
                .ok()
                .and_then(|v| v.get("op").and_then(|o| o.as_str()).map(str::to_string));
            match op {
                Some(op) if op != "subscribe" && op != "unsubscribe" => {
                    format!("{op} is not supported by this server (it only publishes)")
                }
                _ => format!("not a message of the protocol: {e}"),
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_newer_subprotocol_wins_and_none_of_ours_is_refused() {
        assert_eq!(
            choose_subprotocol("foxglove.websocket.v1, foxglove.sdk.v1"),
            Some("foxglove.sdk.v1")
        );
        assert_eq!(choose_subprotocol("foxglove.websocket.v1"), Some("foxglove.websocket.v1"));
        assert_eq!(choose_subprotocol("chat"), None);
    }

    #[test]
    fn a_message_frame_is_opcode_subscription_time_payload() {
        let f = message_data(7, 0x0102_0304_0506_0708, b"{}");
        assert_eq!(f, [1, 7, 0, 0, 0, 8, 7, 6, 5, 4, 3, 2, 1, b'{', b'}']);
    }

    #[test]
    fn client_messages_parse_and_others_say_why_not() {
        let m =
            ClientMessage::parse(r#"{"op":"subscribe","subscriptions":[{"id":3,"channelId":1}]}"#);
        assert_eq!(
            m,
            Ok(ClientMessage::Subscribe {
                subscriptions: vec![Subscription { id: 3, channel_id: 1 }]
            })
        );
        let m = ClientMessage::parse(r#"{"op":"unsubscribe","subscriptionIds":[3]}"#);
        assert_eq!(m, Ok(ClientMessage::Unsubscribe { subscription_ids: vec![3] }));
        let e = ClientMessage::parse(r#"{"op":"advertise","channels":[]}"#);
        assert!(e.is_err_and(|e| e.contains("advertise is not supported")));
    }
}
