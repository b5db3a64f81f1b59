//! Randomised round trips: decode(encode(m)) == m, bit for bit.

use msgs::builtin_interfaces::Time;
use msgs::foraging_msgs::{EpisodeTask, EvaluationBatch, FootBotSensors, GenerationStats};
use msgs::std_msgs::Header;
use msgs::{decode_cdr, encode_cdr};
use proptest::prelude::*;

fn header() -> impl Strategy<Value = Header> {
    (any::<i32>(), any::<u32>(), "[a-z_/0-9]{0,24}")
        .prop_map(|(sec, nanosec, frame)| Header::new(Time { sec, nanosec }, frame))
}

/// Any f64 bit pattern except NaN (NaN != NaN would fail equality, not the codec).
fn value() -> impl Strategy<Value = f64> {
    any::<u64>()
        .prop_map(f64::from_bits)
        .prop_filter("not NaN", |v| !v.is_nan())
}

proptest! {
    #[test]
    fn sensors_round_trip(
        header in header(),
        trial in any::<u64>(),
        light in prop::array::uniform24(value()),
        proximity in prop::array::uniform24(value()),
        ground in prop::array::uniform4(value()),
        lidar in prop::array::uniform8(value()),
    ) {
        let m = FootBotSensors { header, trial, light, proximity, ground, lidar };
        let bytes = encode_cdr(&m);
        // Fixed arrays carry no length: the size depends only on the frame id.
        let frame = m.header.frame_id.len() + 1;
        let body = 8 + 4 + frame;
        prop_assert_eq!(bytes.len(), 4 + body.next_multiple_of(8) + 8 + 60 * 8);
        prop_assert_eq!(decode_cdr::<FootBotSensors>(&bytes).unwrap(), m);
    }

    #[test]
    fn generation_stats_round_trip(
        header in header(),
        behaviour in "[a-z]{0,12}",
        numbers in any::<(u32, u32, u32, u64)>(),
        fitness in prop::collection::vec(value(), 0..100),
        best_genome in prop::collection::vec(value(), 0..600),
        moments in (value(), value(), value(), value()),
    ) {
        let m = GenerationStats {
            header, behaviour, team_size: numbers.0, run: numbers.1, generation: numbers.2,
            best: moments.0, mean: moments.1, median: moments.2, std: moments.3,
            fitness, best_genome, seed: numbers.3,
        };
        prop_assert_eq!(decode_cdr::<GenerationStats>(&encode_cdr(&m)).unwrap(), m);
    }

    #[test]
    fn batch_round_trip(
        worker in "[a-z0-9_]{0,10}",
        ids in any::<(u64, u32, u32, u32, u32)>(),
        genomes in prop::collection::vec(value(), 0..1100),
        tasks in prop::collection::vec(any::<(u32, u64)>(), 0..20),
    ) {
        let m = EvaluationBatch {
            worker, batch_id: ids.0, behaviour: "collector".into(), team_size: ids.1,
            substeps: ids.2, ticks: ids.3, ticks_per_second: ids.4, genomes,
            tasks: tasks.into_iter().map(|(index, seed)| EpisodeTask { index, seed }).collect(),
        };
        prop_assert_eq!(decode_cdr::<EvaluationBatch>(&encode_cdr(&m)).unwrap(), m);
    }
}
