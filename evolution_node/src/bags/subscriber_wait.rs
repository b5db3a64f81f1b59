//! When `bag play --wait-for-subscribers` stops waiting and starts to play.
//!
//! Waiting for a subscriber on every played topic fails the common case of a
//! subscriber that reads only some of them (an rclpy node on 4 of a trial's 11
//! topics waited the whole limit). So the wait also ends once at least one topic
//! has a subscriber and [`SETTLE`] has passed with no further topic matched: a
//! node's subscriptions are matched within a few hundred milliseconds of each
//! other.

use std::time::Duration;

use tokio::time::Instant;

/// How long the set of matched topics must stay the same, once one is matched,
/// before playing starts without the rest.
pub const SETTLE: Duration = Duration::from_secs(1);

/// Why the wait ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WaitEnd {
    /// Every played topic has a subscriber.
    AllMatched,
    /// Some have, and no other was matched for [`SETTLE`].
    Settled,
    /// The limit passed.
    Limit,
}

/// The state of one wait.
#[derive(Debug)]
pub struct SubscriberWait {
    deadline: Instant,
    matched: usize,
    changed: Instant,
}

impl SubscriberWait {
    /// A wait that starts at `now` and ends at `now + limit` at the latest.
    pub fn new(now: Instant, limit: Duration) -> Self {
        Self {
            deadline: now + limit,
            matched: 0,
            changed: now,
        }
    }

    /// With `matched` of `topics` played topics matched at `now`: whether the wait
    /// is over, and why.
    pub fn poll(&mut self, now: Instant, matched: usize, topics: usize) -> Option<WaitEnd> {
        if matched != self.matched {
            self.matched = matched;
            self.changed = now;
        }
        if matched >= topics {
            Some(WaitEnd::AllMatched)
        } else if matched > 0 && now >= self.changed + SETTLE {
            Some(WaitEnd::Settled)
        } else if now >= self.deadline {
            Some(WaitEnd::Limit)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_subscriber_of_some_topics_ends_the_wait_once_its_matches_settle() {
        let start = Instant::now();
        let at = |ms: u64| start + Duration::from_millis(ms);
        let mut wait = SubscriberWait::new(start, Duration::from_secs(30));
        assert_eq!(wait.poll(at(0), 0, 11), None);
        assert_eq!(wait.poll(at(500), 2, 11), None);
        assert_eq!(wait.poll(at(900), 4, 11), None);
        assert_eq!(wait.poll(at(1800), 4, 11), None);
        assert_eq!(wait.poll(at(1900), 4, 11), Some(WaitEnd::Settled));
    }

    #[test]
    fn every_topic_matched_ends_it_at_once_and_nobody_waits_the_limit() {
        let start = Instant::now();
        let at = |ms: u64| start + Duration::from_millis(ms);
        let mut wait = SubscriberWait::new(start, Duration::from_secs(10));
        assert_eq!(wait.poll(at(100), 3, 3), Some(WaitEnd::AllMatched));
        let mut nobody = SubscriberWait::new(start, Duration::from_secs(10));
        assert_eq!(nobody.poll(at(9_999), 0, 3), None);
        assert_eq!(nobody.poll(at(10_000), 0, 3), Some(WaitEnd::Limit));
    }
}
