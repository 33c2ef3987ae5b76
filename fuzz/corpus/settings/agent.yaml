batch_size: 32
hidden_units: 16
learning_rate: 3e-4
