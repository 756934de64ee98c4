"""targeted batches: grains sampled and grains inside the box

Revision ID: 0006
Revises: 0005
Create Date: 2026-12-20
"""

from alembic import op
import sqlalchemy as sa


revision = '0006'
down_revision = '0005'
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table('job_batches', schema=None) as batch_op:
        batch_op.add_column(sa.Column('sampled', sa.Integer(), nullable=True))
        batch_op.add_column(sa.Column('hits', sa.Integer(), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table('job_batches', schema=None) as batch_op:
        batch_op.drop_column('hits')
        batch_op.drop_column('sampled')
