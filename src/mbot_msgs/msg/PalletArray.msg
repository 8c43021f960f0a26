# Ground truth of every pallet (topic `ground_truth/pallets`, frame `map`).
Header header
Pallet[] pallets
