"""batch stage timings; grain sample buckets and their (bucket, d) index for sampled statistics

Revision ID: 0005
Revises: 0002
Create Date: 2026-12-18
"""

from alembic import op
import sqlalchemy as sa


revision = '0005'
down_revision = '0004'
branch_labels = None
depends_on = None

BUCKETS = 1024  # sandgen.catalog.models.SAMPLE_BUCKETS at the time of this revision


def upgrade() -> None:
    with op.batch_alter_table('job_batches', schema=None) as batch_op:
        batch_op.add_column(sa.Column('timings', sa.JSON(), nullable=True))
    with op.batch_alter_table('grains', schema=None) as batch_op:
        batch_op.add_column(sa.Column('sample_bucket', sa.SmallInteger(), server_default='0', nullable=False))
    # Existing grains get the bucket of their id: its first four hex digits modulo BUCKETS.
    bind = op.get_bind()
    if bind.dialect.name == 'postgresql':
        op.execute(f"UPDATE grains SET sample_bucket = ('x' || substr(id, 1, 4))::bit(16)::int % {BUCKETS}")
    else:
        rows = bind.execute(sa.text('SELECT id FROM grains')).scalars().all()
        for grain_id in rows:
            bind.execute(sa.text('UPDATE grains SET sample_bucket = :b WHERE id = :id'),
                         {'b': int(grain_id[:4], 16) % BUCKETS, 'id': grain_id})
    with op.batch_alter_table('grains', schema=None) as batch_op:
        batch_op.create_index('ix_grains_sample_d', ['sample_bucket', 'd'], unique=False,
                              postgresql_include=['c', 'f', 'e'])


def downgrade() -> None:
    with op.batch_alter_table('grains', schema=None) as batch_op:
        batch_op.drop_index('ix_grains_sample_d', postgresql_include=['c', 'f', 'e'])
        batch_op.drop_column('sample_bucket')
    with op.batch_alter_table('job_batches', schema=None) as batch_op:
        batch_op.drop_column('timings')
