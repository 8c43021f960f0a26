# Parameters of tf_relay (private, ~name): scripts/tf_relay, mbot_common.tf_relay.
input: /tf_bag               # the topic the bag's /tf is played on (rosbag play ... /tf:=/tf_bag)
drop_children: [odom]        # child frames whose transforms are not relayed (the bag's own map -> odom)
