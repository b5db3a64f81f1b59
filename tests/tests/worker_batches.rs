//! Bad evaluation batches from a DDS peer (docs/RELIABILITY.md): a participant of this test
//! process sends a `sim_node` worker batches no evolution node would send: an
//! absurd number of episodes, genomes of the wrong length, an unknown task kind,
//! a NaN gene, and a flood of batches. The worker answers each with an error of
//! the right kind (`EvaluationResults::error_kind`), keeps its queue bounded and
//! still evaluates a good batch. Run inside `../shared/netns`.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use controller::network::GENOME_LENGTH;
use integration_tests::{Node, binary, domains, require_dds};
use msgs::foraging_msgs::{EpisodeTask, EvaluationBatch, EvaluationResults};
use msgs::ros::ros2_client::{Publisher, Subscription};
use msgs::ros::{RosArgs, RosNode};
use msgs::topics;
use sim_node::worker::{MAX_EPISODES, MAX_TICKS, MAX_WAITING};

/// Long enough for any wait here on a loaded 2-core machine; a hang fails.
const LIMIT: Duration = Duration::from_secs(120);
const WORKER: &str = "sim_target";

/// A batch for the worker of `tasks` episodes of `ticks` ticks with good genomes.
fn batch(batch_id: u64, tasks: u32, ticks: u32) -> EvaluationBatch {
    EvaluationBatch {
        worker: WORKER.into(),
        batch_id,
        behaviour: "generalist".into(),
        team_size: 1,
        substeps: 2,
        ticks,
        ticks_per_second: 10,
        genomes: vec![0.1; tasks as usize * GENOME_LENGTH],
        tasks: (0..tasks)
            .map(|index| EpisodeTask {
                index,
                seed: u64::from(index),
            })
            .collect(),
    }
}

struct Dispatcher {
    // Field order is drop order: the endpoints before their node.
    batches: Publisher<EvaluationBatch>,
    results: Subscription<EvaluationResults>,
    _node: RosNode,
}

impl Dispatcher {
    fn new(domain: u16) -> Dispatcher {
        let mut node = RosNode::on_domain(domain, "bad_dispatcher", "/", &RosArgs::default())
            .expect("a DDS participant");
        Dispatcher {
            batches: topics::BATCHES.publisher(&mut node).unwrap(),
            results: topics::RESULTS.subscription(&mut node).unwrap(),
            _node: node,
        }
    }

    fn send(&self, batch: EvaluationBatch) {
        self.batches.publish(batch).expect("publishing a batch");
    }

    /// The results of every batch in `ids`, waiting at most the limit.
    fn results(&self, ids: &[u64]) -> BTreeMap<u64, EvaluationResults> {
        let mut got = BTreeMap::new();
        let deadline = Instant::now() + LIMIT;
        while ids.iter().any(|id| !got.contains_key(id)) {
            assert!(
                Instant::now() < deadline,
                "results of {:?} missing, got {:?}",
                ids,
                got.keys()
            );
            match self.results.take() {
                Ok(Some((results, _))) => {
                    got.insert(results.batch_id, results);
                }
                _ => std::thread::sleep(Duration::from_millis(5)),
            }
        }
        got
    }
}

fn start_worker(domain: u16) -> Node {
    let mut worker = Node::start(
        &binary("sim_node"),
        &["--worker", "--name", WORKER, "--threads", "1"],
        domain,
    );
    let lines = worker.stderr_lines();
    let ready = std::iter::from_fn(|| lines.recv_timeout(LIMIT).ok())
        .any(|line| line.contains("ready with"));
    assert!(ready, "the worker never got ready");
    // Keep draining its stderr so that it never blocks on a full pipe.
    std::thread::spawn(move || while lines.recv().is_ok() {});
    worker
}

#[test]
fn bad_batches_are_answered_with_their_error_kind() {
    require_dds("bad_batches_are_answered_with_their_error_kind");
    let domain = domains::WORKER_BAD_BATCHES;
    let worker = start_worker(domain);
    let dispatcher = Dispatcher::new(domain);
    let mut absurd = batch(1, 0, 10);
    absurd.tasks = vec![EpisodeTask { index: 0, seed: 0 }; MAX_EPISODES + 1];
    let mut short = batch(2, 2, 10);
    short.genomes.pop();
    let mut unknown = batch(3, 1, 10);
    unknown.behaviour = "juggler".into();
    let mut nan = batch(4, 1, 10);
    nan.genomes[17] = f64::NAN;
    let good = batch(5, 2, 10);
    for b in [absurd, short, unknown, nan, good] {
        dispatcher.send(b);
    }
    let results = dispatcher.results(&[1, 2, 3, 4, 5]);
    let kinds: Vec<u8> = (1..=5).map(|id| results[&id].error_kind).collect();
    assert_eq!(
        kinds,
        [
            EvaluationResults::ERROR_BAD_REQUEST,
            EvaluationResults::ERROR_BAD_REQUEST,
            EvaluationResults::ERROR_BAD_REQUEST,
            EvaluationResults::ERROR_BAD_GENOME,
            EvaluationResults::ERROR_NONE,
        ]
    );
    assert!(
        results[&1].error.contains("episodes"),
        "{}",
        results[&1].error
    );
    assert!(
        results[&2].error.contains("genome values"),
        "{}",
        results[&2].error
    );
    assert!(
        results[&3].error.contains("juggler"),
        "{}",
        results[&3].error
    );
    assert!(
        results[&4].error.contains("gene 17 is NaN"),
        "{}",
        results[&4].error
    );
    for id in 1..=4 {
        assert!(results[&id].fitness.is_empty() && results[&id].indices.is_empty());
    }
    assert_eq!(results[&5].indices, vec![0, 1]);
    assert_eq!(results[&5].fitness.len(), 2);
    assert!(results[&5].error.is_empty());
    assert!(worker.terminate().success());
}

#[test]
fn a_flood_of_batches_is_refused_beyond_the_queue() {
    require_dds("a_flood_of_batches_is_refused_beyond_the_queue");
    let domain = domains::WORKER_BATCH_FLOOD;
    let worker = start_worker(domain);
    let dispatcher = Dispatcher::new(domain);
    // The first batch keeps the worker busy (ten simulated hours), the next
    // MAX_WAITING wait, the rest are refused at once.
    let sent = MAX_WAITING as u64 + 11;
    for id in 0..sent {
        dispatcher.send(batch(100 + id, 1, MAX_TICKS));
    }
    let refused: Vec<u64> = (100 + MAX_WAITING as u64 + 1..100 + sent).collect();
    let results = dispatcher.results(&refused);
    for id in &refused {
        let r = &results[id];
        assert_eq!(
            r.error_kind,
            EvaluationResults::ERROR_BAD_REQUEST,
            "{}",
            r.error
        );
        assert!(r.error.contains("already wait"), "{}", r.error);
    }
    // No other batch was answered: one runs, the others wait.
    assert!(results.keys().all(|id| refused.contains(id)), "{results:?}");
    assert!(worker.terminate().success());
}
