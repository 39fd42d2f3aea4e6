//! The DDS transport: ROS 2 topics over RTPS with rustdds, pure Rust, no ROS install. A [`Node`]
//! is one DDS participant; its publications and subscriptions carry [`Message`]s in the CDR of
//! [`crate::cdr::encode`], with ROS 2's default QoS (reliable, volatile, keep last 10) unless
//! given one ([`crate::qos`]), and ROS 2's
//! names on the wire (`rt/<topic>`, `pkg::msg::dds_::Type_`), so ROS 2 nodes see them as their
//! own. Discovery multicasts: tests open participants only inside a private network namespace.

use std::marker::PhantomData;

use byteorder::LittleEndian;

use rustdds::no_key::{DataReader, DataWriter};
use rustdds::policy::{Durability, History, Reliability};
use rustdds::{
    CDRDeserializerAdapter, CDRSerializerAdapter, DomainParticipant, QosPolicies, QosPolicyBuilder,
    TopicKind,
};

use crate::cdr::Message;
use crate::qos::{self, Qos};
use crate::topic::dds_topic_name;

/// What went wrong on the DDS side.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DdsError {
    /// The participant, a topic, a writer or a reader could not be made.
    #[error("DDS: cannot create {what}")]
    Create {
        /// What was being made (`the participant`, `a writer on rt/tf`).
        what: String,
        /// rustdds's error.
        #[source]
        source: rustdds::dds::CreateError,
    },
    /// A message could not be sent.
    #[error("DDS: publishing on {topic}")]
    Write {
        /// The DDS topic.
        topic: String,
        /// rustdds's error, without the unsent message.
        #[source]
        source: rustdds::dds::WriteError<()>,
    },
    /// A received sample could not be read (it did not decode as the topic's type).
    #[error("DDS: reading {topic}")]
    Read {
        /// The DDS topic.
        topic: String,
        /// rustdds's error.
        #[source]
        source: rustdds::dds::ReadError,
    },
}

/// ROS 2's default QoS for topics (`rmw_qos_profile_default`).
fn ros_default_qos() -> QosPolicies {
    QosPolicyBuilder::new()
        .reliability(Reliability::Reliable {
            max_blocking_time: rustdds::Duration::from_millis(100),
        })
        .history(History::KeepLast { depth: 10 })
        .build()
}

/// `qos` as rustdds's policies.
fn policies(qos: &Qos) -> QosPolicies {
    let reliability = match qos.reliability {
        qos::Reliability::Reliable => {
            Reliability::Reliable { max_blocking_time: rustdds::Duration::from_millis(100) }
        }
        qos::Reliability::BestEffort => Reliability::BestEffort,
    };
    let durability = match qos.durability {
        qos::Durability::Volatile => Durability::Volatile,
        qos::Durability::TransientLocal => Durability::TransientLocal,
    };
    let depth = i32::try_from(qos.depth).unwrap_or(i32::MAX);
    QosPolicyBuilder::new()
        .reliability(reliability)
        .durability(durability)
        .history(History::KeepLast { depth })
        .build()
}

/// One DDS participant in domain `domain_id` (ROS_DOMAIN_ID), with one publisher and one
/// subscriber for all its topics.
pub struct Node {
    participant: DomainParticipant,
    publisher: rustdds::Publisher,
    subscriber: rustdds::Subscriber,
    qos: QosPolicies,
}

impl std::fmt::Debug for Node {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Node").field("domain", &self.participant.domain_id()).finish()
    }
}

impl Node {
    /// Joins DDS domain `domain_id`.
    pub fn new(domain_id: u16) -> Result<Self, DdsError> {
        let create = |what: &str| {
            let what = what.to_string();
            move |source| DdsError::Create { what, source }
        };
        let qos = ros_default_qos();
        let participant = DomainParticipant::new(domain_id).map_err(create("the participant"))?;
        let publisher = participant.create_publisher(&qos).map_err(create("the publisher"))?;
        let subscriber = participant.create_subscriber(&qos).map_err(create("the subscriber"))?;
        Ok(Self { participant, publisher, subscriber, qos })
    }

    fn topic<M: Message>(&self, topic: &str) -> Result<(rustdds::Topic, String), DdsError> {
        let name = dds_topic_name(topic);
        let made = self.participant.create_topic(
            name.clone(),
            M::DDS_TYPE.to_string(),
            &self.qos,
            TopicKind::NoKey,
        );
        made.map(|t| (t, name.clone()))
            .map_err(|source| DdsError::Create { what: format!("the topic {name}"), source })
    }

    /// A publication of `M` on ROS 2 topic `topic` (`/servo_node/delta_twist_cmds`), with ROS
    /// 2's default QoS.
    pub fn publication<M: Message>(&self, topic: &str) -> Result<Publication<M>, DdsError> {
        self.publication_with(topic, None)
    }

    /// A publication with `qos` (ROS 2's default QoS for `None`).
    pub fn publication_with<M: Message>(
        &self,
        topic: &str,
        qos: Option<&Qos>,
    ) -> Result<Publication<M>, DdsError> {
        let (t, name) = self.topic::<M>(topic)?;
        let writer = self
            .publisher
            .create_datawriter_no_key::<M, CDRSerializerAdapter<M, LittleEndian>>(
                &t,
                qos.map(policies),
            )
            .map_err(|source| DdsError::Create { what: format!("a writer on {name}"), source })?;
        Ok(Publication { writer, topic: name })
    }

    /// A subscription to `M` on ROS 2 topic `topic`, with ROS 2's default QoS.
    pub fn subscription<M: Message + 'static>(
        &self,
        topic: &str,
    ) -> Result<Subscription<M>, DdsError> {
        self.subscription_with(topic, None)
    }

    /// A subscription with `qos` (ROS 2's default QoS for `None`).
    pub fn subscription_with<M: Message + 'static>(
        &self,
        topic: &str,
        qos: Option<&Qos>,
    ) -> Result<Subscription<M>, DdsError> {
        let (t, name) = self.topic::<M>(topic)?;
        let reader = self
            .subscriber
            .create_datareader_no_key::<M, CDRDeserializerAdapter<M>>(&t, qos.map(policies))
            .map_err(|source| DdsError::Create { what: format!("a reader on {name}"), source })?;
        Ok(Subscription { reader, topic: name, message: PhantomData })
    }
}

/// Sends one message type on one topic.
pub struct Publication<M: Message> {
    writer: DataWriter<M, CDRSerializerAdapter<M, LittleEndian>>,
    topic: String,
}

impl<M: Message> std::fmt::Debug for Publication<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Publication").field("topic", &self.topic).finish()
    }
}

impl<M: Message> Publication<M> {
    /// Publishes `message`.
    pub fn publish(&self, message: M) -> Result<(), DdsError> {
        self.writer
            .write(message, None)
            .map_err(|e| DdsError::Write { topic: self.topic.clone(), source: e.forget_data() })
    }

    /// Publishes `message` and waits, at most `max_wait`, until every matched reader has
    /// acknowledged it: for a last message (a stop command) that must not die with the process.
    /// Whether all acknowledged in time.
    pub fn publish_acknowledged(
        &self,
        message: M,
        max_wait: std::time::Duration,
    ) -> Result<bool, DdsError> {
        self.publish(message)?;
        self.writer
            .wait_for_acknowledgments(max_wait)
            .map_err(|e| DdsError::Write { topic: self.topic.clone(), source: e.forget_data() })
    }
}

/// Receives one message type on one topic.
pub struct Subscription<M: Message + 'static> {
    reader: DataReader<M, CDRDeserializerAdapter<M>>,
    topic: String,
    message: PhantomData<M>,
}

impl<M: Message> std::fmt::Debug for Subscription<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Subscription").field("topic", &self.topic).finish()
    }
}

impl<M: Message + 'static> Subscription<M> {
    /// The oldest message received and not yet taken, if any; never waits.
    pub fn take(&mut self) -> Result<Option<M>, DdsError> {
        let sample = self
            .reader
            .take_next_sample()
            .map_err(|source| DdsError::Read { topic: self.topic.clone(), source })?;
        Ok(sample.map(|s| s.into_value()))
    }
}
