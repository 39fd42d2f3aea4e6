//! The live view's server: listens on one address, speaks the Foxglove WebSocket protocol to
//! every viewer on its own thread, and takes the run's messages from [`LivePublisher`], the
//! WebSocket sink of the run's channels.
//!
//! The control loop never waits for a viewer: the publisher serialises a message once and
//! offers it to each viewer's bounded queue; a full queue (a slow viewer) drops the message and
//! counts it. Viewers that connect late get the latest plan, facts and report and every scene
//! entity as last published, so the 3D panel shows the kitchen whenever it opens.

use std::collections::BTreeMap;
use std::io::ErrorKind;
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, SyncSender, TrySendError};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use serde_json::{Value, json};
use tungstenite::handshake::server::{ErrorResponse, Request, Response};
use tungstenite::http::HeaderValue;
use tungstenite::protocol::WebSocketConfig;
use tungstenite::{Message, WebSocket};

use crate::error::{Error, Result};
use crate::live::protocol::{self, ClientMessage};
use crate::record::channels::nanos;
use crate::record::{ChannelDef, ChannelSink, RunChannels, run_channels};

/// Where `--live` listens when given no address: loopback only.
pub const DEFAULT_ADDR: &str = "127.0.0.1:8765";
/// Messages waiting for one viewer before newer ones are dropped: about two seconds of a
/// kitchen run at its densest (movement, /tf and /log every cycle).
const QUEUE: usize = 1024;
/// How long the server waits for viewers to receive what is queued when the run ends.
const DRAIN: Duration = Duration::from_secs(3);
/// How often idle threads look at the stop flags.
const POLL: Duration = Duration::from_millis(10);
/// Topics whose last message a viewer that subscribes late gets at once.
const LATCHED: [&str; 3] = ["/is2l/plan", "/is2l/facts", "/is2l/report"];

/// One message, serialised once for every viewer.
#[derive(Debug)]
struct Frame {
    channel: u32,
    time_ns: u64,
    payload: Arc<[u8]>,
}

/// What a late viewer is sent on subscribing.
#[derive(Debug, Default)]
struct Latched {
    last: BTreeMap<u32, Arc<Frame>>,
    /// Every scene entity by id, as last published, with its time.
    entities: BTreeMap<String, (u64, Value)>,
}

#[derive(Debug)]
struct Shared {
    channels: Vec<ChannelDef>,
    viewers: Mutex<Vec<SyncSender<Arc<Frame>>>>,
    /// How many viewers are connected, read by the publisher without the lock.
    connected: AtomicUsize,
    latched: Mutex<Latched>,
    /// Set once a viewer subscribed to a channel, for [`LiveServer::wait_for_viewer`].
    subscribed: (Mutex<bool>, Condvar),
    closing: AtomicBool,
    published: AtomicU64,
    dropped: AtomicU64,
    viewers_seen: AtomicUsize,
}

/// A lock whose holder panicked still guards consistent data here (plain maps and lists).
fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// What the live view did, for the run's last words.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LiveStats {
    /// Viewers that connected.
    pub viewers: usize,
    /// Messages offered to viewers.
    pub published: u64,
    /// Messages a viewer's full queue dropped.
    pub dropped: u64,
}

/// A Foxglove WebSocket server for a run's channels; see the module docs.
#[derive(Debug)]
pub struct LiveServer {
    addr: SocketAddr,
    shared: Arc<Shared>,
    acceptor: Option<JoinHandle<()>>,
    sessions: Arc<Mutex<Vec<JoinHandle<()>>>>,
}

impl LiveServer {
    /// Listens on `addr` (`127.0.0.1:8765`; port 0 picks a free one, see
    /// [`LiveServer::local_addr`]) and serves viewers until [`LiveServer::finish`].
    pub fn bind(addr: &str) -> Result<Self> {
        let live = |source| Error::Live { addr: addr.to_string(), source };
        let listener = TcpListener::bind(addr).map_err(live)?;
        let local = listener.local_addr().map_err(live)?;
        // Polled, so the acceptor sees `finish` without a connection to wake it.
        listener.set_nonblocking(true).map_err(live)?;
        let shared = Arc::new(Shared {
            channels: run_channels(),
            viewers: Mutex::new(Vec::new()),
            connected: AtomicUsize::new(0),
            latched: Mutex::new(Latched::default()),
            subscribed: (Mutex::new(false), Condvar::new()),
            closing: AtomicBool::new(false),
            published: AtomicU64::new(0),
            dropped: AtomicU64::new(0),
            viewers_seen: AtomicUsize::new(0),
        });
        let sessions = Arc::new(Mutex::new(Vec::new()));
        let acceptor = {
            let (shared, sessions) = (Arc::clone(&shared), Arc::clone(&sessions));
            std::thread::Builder::new()
                .name("live-accept".into())
                .spawn(move || accept(&listener, &shared, &sessions))
                .map_err(live)?
        };
        Ok(Self { addr: local, shared, acceptor: Some(acceptor), sessions })
    }

    /// The address it listens on.
    pub fn local_addr(&self) -> SocketAddr {
        self.addr
    }

    /// The sink that offers a run's messages to the viewers.
    pub fn publisher(&self) -> LivePublisher {
        LivePublisher { shared: Arc::clone(&self.shared) }
    }

    /// An observer that shows a run to the viewers: the run's channels into [`Self::publisher`].
    pub fn observer(&self) -> RunChannels<LivePublisher> {
        RunChannels::new(self.publisher())
    }

    /// Blocks until a viewer has subscribed to a channel or `stop` is set; true for a viewer.
    pub fn wait_for_viewer(&self, stop: &AtomicBool) -> bool {
        let (flag, changed) = &self.shared.subscribed;
        let mut subscribed = lock(flag);
        while !*subscribed {
            if stop.load(Ordering::Relaxed) {
                return false;
            }
            subscribed = changed
                .wait_timeout(subscribed, Duration::from_millis(100))
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .0;
        }
        true
    }

    /// Lets the viewers receive what is queued (for a few seconds at most), closes their
    /// connections and stops listening.
    pub fn finish(mut self) -> LiveStats {
        self.shared.closing.store(true, Ordering::Relaxed);
        let deadline = Instant::now() + DRAIN + Duration::from_secs(1);
        if let Some(a) = self.acceptor.take() {
            let _ = a.join();
        }
        let sessions = std::mem::take(&mut *lock(&self.sessions));
        for s in sessions {
            while !s.is_finished() && Instant::now() < deadline {
                std::thread::sleep(POLL);
            }
            // A viewer that still has not closed is left to its thread, which ends with the
            // process; the run does not wait longer for it.
            if s.is_finished() {
                let _ = s.join();
            }
        }
        LiveStats {
            viewers: self.shared.viewers_seen.load(Ordering::Relaxed),
            published: self.shared.published.load(Ordering::Relaxed),
            dropped: self.shared.dropped.load(Ordering::Relaxed),
        }
    }
}

impl Drop for LiveServer {
    fn drop(&mut self) {
        self.shared.closing.store(true, Ordering::Relaxed);
    }
}

/// The WebSocket sink of the run's channels: offers each message to every viewer without
/// waiting (see the module docs).
#[derive(Debug, Clone)]
pub struct LivePublisher {
    shared: Arc<Shared>,
}

impl ChannelSink for LivePublisher {
    /// The latched topics (rare messages a late viewer gets) always; the rest, `/scene` too,
    /// only while a viewer is connected: the run's channels publish the whole scene again
    /// when the first viewer comes.
    fn wants(&self, topic: &'static str) -> bool {
        LATCHED.contains(&topic) || self.shared.connected.load(Ordering::Relaxed) > 0
    }

    fn publish(&mut self, topic: &'static str, time: f64, message: &Value) {
        let shared = &self.shared;
        let Some(index) = shared.channels.iter().position(|c| c.topic == topic) else { return };
        let latched = topic == "/scene" || LATCHED.contains(&topic);
        // Nobody to tell and nothing a later viewer needs: the loop pays nothing more.
        if !self.wants(topic) {
            return;
        }
        let time_ns = nanos(time);
        if topic == "/scene" {
            let mut l = lock(&shared.latched);
            for entity in message.get("entities").and_then(Value::as_array).into_iter().flatten() {
                if let Some(id) = entity.get("id").and_then(Value::as_str) {
                    l.entities.insert(id.to_string(), (time_ns, entity.clone()));
                }
            }
        }
        let Ok(payload) = serde_json::to_vec(message) else { return };
        let frame = Arc::new(Frame {
            channel: protocol::channel_id(index),
            time_ns,
            payload: payload.into(),
        });
        if latched && topic != "/scene" {
            lock(&shared.latched).last.insert(frame.channel, Arc::clone(&frame));
        }
        shared.published.fetch_add(1, Ordering::Relaxed);
        let mut viewers = lock(&shared.viewers);
        viewers.retain(|v| match v.try_send(Arc::clone(&frame)) {
            Ok(()) => true,
            Err(TrySendError::Full(_)) => {
                shared.dropped.fetch_add(1, Ordering::Relaxed);
                true
            }
            Err(TrySendError::Disconnected(_)) => false,
        });
        shared.connected.store(viewers.len(), Ordering::Relaxed);
    }
}

fn accept(listener: &TcpListener, shared: &Arc<Shared>, sessions: &Mutex<Vec<JoinHandle<()>>>) {
    while !shared.closing.load(Ordering::Relaxed) {
        match listener.accept() {
            Ok((stream, peer)) => {
                let (tx, rx) = std::sync::mpsc::sync_channel(QUEUE);
                {
                    let mut viewers = lock(&shared.viewers);
                    viewers.push(tx);
                    shared.connected.store(viewers.len(), Ordering::Relaxed);
                }
                let shared = Arc::clone(shared);
                let spawned =
                    std::thread::Builder::new().name(format!("live-{peer}")).spawn(move || {
                        if let Err(e) = serve(stream, &shared, &rx) {
                            tracing::debug!("live viewer {peer}: {e}");
                        }
                    });
                match spawned {
                    Ok(handle) => lock(sessions).push(handle),
                    Err(e) => tracing::warn!("live viewer {peer} not served: {e}"),
                }
            }
            Err(e) if e.kind() == ErrorKind::WouldBlock => std::thread::sleep(POLL),
            Err(e) => {
                tracing::warn!("live view: accepting a viewer failed: {e}");
                std::thread::sleep(POLL);
            }
        }
    }
}

/// The WebSocket handshake, answering with the subprotocol the viewer offered; a client
/// offering none of Foxglove's is refused (HTTP 400), as the protocol asks.
fn handshake(stream: TcpStream) -> std::result::Result<WebSocket<TcpStream>, String> {
    let negotiate = |request: &Request, mut response: Response| {
        let offered = request
            .headers()
            .get_all("Sec-WebSocket-Protocol")
            .iter()
            .filter_map(|v| v.to_str().ok())
            .collect::<Vec<_>>()
            .join(",");
        match protocol::choose_subprotocol(&offered) {
            Some(p) => {
                response
                    .headers_mut()
                    .insert("Sec-WebSocket-Protocol", HeaderValue::from_static(p));
                Ok(response)
            }
            None => {
                let mut refusal = ErrorResponse::new(Some(format!(
                    "expected the subprotocol {}",
                    protocol::SUBPROTOCOLS.join(" or ")
                )));
                *refusal.status_mut() = tungstenite::http::StatusCode::BAD_REQUEST;
                Err(refusal)
            }
        }
    };
    // Bounds what a stalled viewer's socket may hold beyond its queue.
    let config = WebSocketConfig::default().max_write_buffer_size(8 << 20);
    tungstenite::accept_hdr_with_config(stream, negotiate, Some(config))
        .map_err(|e| format!("handshake: {e}"))
}

/// One viewer's session: hello, then its requests and the run's messages until the run ends
/// or the viewer leaves.
fn serve(stream: TcpStream, shared: &Shared, queue: &Receiver<Arc<Frame>>) -> Result<(), String> {
    shared.viewers_seen.fetch_add(1, Ordering::Relaxed);
    stream.set_nodelay(true).map_err(|e| e.to_string())?;
    stream.set_read_timeout(Some(Duration::from_secs(5))).map_err(|e| e.to_string())?;
    let mut ws = handshake(stream)?;
    let session =
        format!("{:x}", nanos(std::time::UNIX_EPOCH.elapsed().unwrap_or_default().as_secs_f64()));
    ws.send(Message::text(protocol::server_info("planner", &session)))
        .map_err(|e| e.to_string())?;
    ws.send(Message::text(protocol::advertise(&shared.channels))).map_err(|e| e.to_string())?;
    ws.get_mut().set_nonblocking(true).map_err(|e| e.to_string())?;
    // channel id → the viewer's subscription ids on it.
    let mut subscriptions: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
    let mut closing_since: Option<Instant> = None;
    loop {
        // The viewer's requests.
        loop {
            match ws.read() {
                Ok(Message::Text(text)) => match ClientMessage::parse(&text) {
                    Ok(m) => handle(m, &mut subscriptions, shared, &mut ws)?,
                    Err(why) => {
                        write(&mut ws, Message::text(protocol::status(1, &why)), &shared.dropped)?;
                    }
                },
                Ok(_) => {}
                Err(tungstenite::Error::Io(e)) if e.kind() == ErrorKind::WouldBlock => break,
                Err(tungstenite::Error::ConnectionClosed | tungstenite::Error::AlreadyClosed) => {
                    return Ok(());
                }
                Err(e) => return Err(e.to_string()),
            }
        }
        // The run's messages.
        match queue.recv_timeout(POLL) {
            Ok(frame) => {
                send_frame(&frame, &subscriptions, &mut ws, &shared.dropped)?;
                for frame in queue.try_iter().take(QUEUE) {
                    send_frame(&frame, &subscriptions, &mut ws, &shared.dropped)?;
                }
            }
            Err(RecvTimeoutError::Timeout) if shared.closing.load(Ordering::Relaxed) => {
                // Everything queued is written: close, and let the viewer answer briefly.
                let since = *closing_since.get_or_insert_with(|| {
                    let _ = ws.close(None);
                    Instant::now()
                });
                if since.elapsed() > Duration::from_secs(1) {
                    return Ok(());
                }
            }
            Err(RecvTimeoutError::Timeout) => {}
            Err(RecvTimeoutError::Disconnected) => return Ok(()),
        }
        match ws.flush() {
            Ok(()) => {}
            Err(tungstenite::Error::Io(e)) if e.kind() == ErrorKind::WouldBlock => {}
            Err(tungstenite::Error::ConnectionClosed) => return Ok(()),
            Err(e) => return Err(e.to_string()),
        }
    }
}

/// Queues `message` on the socket; a full socket buffer drops it (the viewer is too slow),
/// counted in `dropped`.
fn write(
    ws: &mut WebSocket<TcpStream>,
    message: Message,
    dropped: &AtomicU64,
) -> Result<(), String> {
    match ws.write(message) {
        Ok(()) => Ok(()),
        Err(tungstenite::Error::WriteBufferFull(_)) => {
            dropped.fetch_add(1, Ordering::Relaxed);
            Ok(())
        }
        Err(tungstenite::Error::Io(e)) if e.kind() == ErrorKind::WouldBlock => Ok(()),
        Err(e) => Err(e.to_string()),
    }
}

fn send_frame(
    frame: &Frame,
    subscriptions: &BTreeMap<u32, Vec<u32>>,
    ws: &mut WebSocket<TcpStream>,
    dropped: &AtomicU64,
) -> Result<(), String> {
    for &id in subscriptions.get(&frame.channel).into_iter().flatten() {
        let data = protocol::message_data(id, frame.time_ns, &frame.payload);
        write(ws, Message::binary(data), dropped)?;
    }
    Ok(())
}

fn handle(
    message: ClientMessage,
    subscriptions: &mut BTreeMap<u32, Vec<u32>>,
    shared: &Shared,
    ws: &mut WebSocket<TcpStream>,
) -> Result<(), String> {
    match message {
        ClientMessage::Subscribe { subscriptions: asked } => {
            for s in asked {
                if !(1..=shared.channels.len() as u32).contains(&s.channel_id) {
                    let why = format!("no channel {}", s.channel_id);
                    write(ws, Message::text(protocol::status(2, &why)), &shared.dropped)?;
                    continue;
                }
                subscriptions.entry(s.channel_id).or_default().push(s.id);
                // What a late viewer missed: the latest plan, facts, report or scene.
                let latched = lock(&shared.latched);
                let scene = protocol::channel_id(
                    shared.channels.iter().position(|c| c.topic == "/scene").unwrap_or(usize::MAX),
                );
                if s.channel_id == scene && !latched.entities.is_empty() {
                    let time = latched.entities.values().map(|(t, _)| *t).max().unwrap_or(0);
                    let entities: Vec<&Value> = latched.entities.values().map(|(_, e)| e).collect();
                    let update = json!({ "deletions": [], "entities": entities }).to_string();
                    let data = protocol::message_data(s.id, time, update.as_bytes());
                    write(ws, Message::binary(data), &shared.dropped)?;
                } else if let Some(f) = latched.last.get(&s.channel_id) {
                    let data = protocol::message_data(s.id, f.time_ns, &f.payload);
                    write(ws, Message::binary(data), &shared.dropped)?;
                }
            }
            let (flag, changed) = &shared.subscribed;
            *lock(flag) = true;
            changed.notify_all();
        }
        ClientMessage::Unsubscribe { subscription_ids } => {
            for ids in subscriptions.values_mut() {
                ids.retain(|id| !subscription_ids.contains(id));
            }
            subscriptions.retain(|_, ids| !ids.is_empty());
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A viewer that subscribes and then reads nothing: the publisher never waits for it, and
    /// what does not fit its queue and socket is dropped and counted.
    #[test]
    fn a_viewer_that_never_reads_costs_messages_not_time() {
        let server = LiveServer::bind("127.0.0.1:0").expect("loopback listens");
        let addr = server.local_addr();
        let mut request =
            tungstenite::client::IntoClientRequest::into_client_request(format!("ws://{addr}"))
                .expect("a request");
        request
            .headers_mut()
            .insert("Sec-WebSocket-Protocol", HeaderValue::from_static("foxglove.websocket.v1"));
        let stream = TcpStream::connect(addr).expect("connects");
        let (mut ws, response) = tungstenite::client(request, stream).expect("handshake");
        assert_eq!(
            response.headers().get("Sec-WebSocket-Protocol").and_then(|v| v.to_str().ok()),
            Some("foxglove.websocket.v1")
        );
        let log = protocol::channel_id(
            run_channels().iter().position(|c| c.topic == "/log").expect("a /log channel"),
        );
        let subscribe =
            json!({ "op": "subscribe", "subscriptions": [{ "id": 9, "channelId": log }] });
        ws.send(Message::text(subscribe.to_string())).expect("subscribes");
        assert!(server.wait_for_viewer(&AtomicBool::new(false)));
        let mut publisher = server.publisher();
        let message = json!({ "message": "x".repeat(20_000) });
        let start = Instant::now();
        for k in 0..3000 {
            publisher.publish("/log", f64::from(k) * 0.05, &message);
        }
        let took = start.elapsed();
        let stats = server.finish();
        assert_eq!(stats.published, 3000);
        assert!(stats.dropped > 0, "60 MB to a viewer that reads nothing: {stats:?}");
        assert!(took < Duration::from_secs(20), "publishing waited for the viewer: {took:?}");
        drop(ws);
    }
}
